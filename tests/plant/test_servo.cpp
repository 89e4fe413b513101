// An RC servo driven through its PWM pin at 40 MHz (Tcy 100 ns): pulse
// decoding, the dead band, the step response with and without load, the
// potentiometer line and the current pulses on it, the presets file.
#include "plant/servo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace pic18;

namespace {

constexpr uint64_t kTcyPs = 100'000;
constexpr uint64_t kPerMs = 10'000; // cycles
constexpr uint64_t kFrame = 20 * kPerMs;

ServoSpec hs311() { return load_servo_presets(PIC18_PLANT_DIR "/servos.conf").at("HS-311"); }

struct Rig {
    Pin pwm{"RC0"};
    AnalogNet line{"servo"};
    Servo servo;
    explicit Rig(ServoSpec spec = hs311()) : servo(spec, kTcyPs, pwm, line) {}
    // One pulse of `us` at the start of frame `k`.
    void pulse(uint64_t k, double us) {
        pwm.drive_external(k * kFrame, true);
        pwm.drive_external(k * kFrame + static_cast<uint64_t>(us * 10), false);
    }
    void pulses(uint64_t from, uint64_t to, double us) {
        for (uint64_t k = from; k < to; ++k)
            pulse(k, us);
    }
};

double width_for(double deg) { return 1500 + deg / 90 * 500; }

// Pulses of `us` for `frames` frames; the shaft's angle every 0.1 ms
// between pulses, when the state of that stretch is the servo's own.
std::vector<std::pair<uint64_t, double>> run(Rig &r, uint64_t frames, double us) {
    std::vector<std::pair<uint64_t, double>> trace;
    for (uint64_t k = 0; k < frames; ++k) {
        r.pulse(k, us);
        for (uint64_t c = k * kFrame + 2500; c < (k + 1) * kFrame; c += kPerMs / 10)
            trace.emplace_back(c, r.servo.angle_deg(c));
    }
    return trace;
}

// The first sampled second at which the shaft reaches `deg`.
double reaches(const std::vector<std::pair<uint64_t, double>> &trace, double deg) {
    for (auto [c, a] : trace)
        if (a >= deg)
            return static_cast<double>(c) * 1e-7;
    return 1e9;
}

} // namespace

TEST(Servo, PulseWidthsGiveCentreEndsAndIgnoreNonPulses) {
    Rig r;
    r.pulse(0, 1500);
    EXPECT_DOUBLE_EQ(r.servo.commanded_deg(), 0);
    r.pulse(1, 1000);
    EXPECT_DOUBLE_EQ(r.servo.commanded_deg(), -90);
    r.pulse(2, 2000);
    EXPECT_DOUBLE_EQ(r.servo.commanded_deg(), 90);
    r.pulse(3, 2200); // past the end: the end
    EXPECT_DOUBLE_EQ(r.servo.commanded_deg(), 90);
    r.pulse(4, 1250);
    EXPECT_DOUBLE_EQ(r.servo.commanded_deg(), -45);
    r.pulse(5, 3000); // not a servo pulse: ignored
    EXPECT_DOUBLE_EQ(r.servo.commanded_deg(), -45);
}

// HS-311: 5 us dead band, 0.18 deg/us, so +-0.45 deg give no drive.
TEST(Servo, ErrorsInsideTheDeadBandGiveNoDrive) {
    Rig r;
    r.pulse(0, 1502);
    EXPECT_EQ(r.servo.current_amps(15'100), 0);
    EXPECT_EQ(r.servo.angle_deg(kFrame), 0);
    r.pulse(1, 1504);
    EXPECT_GT(r.servo.current_amps(kFrame + 15'100), 0);
    EXPECT_GT(r.servo.angle_deg(2 * kFrame), 0);
}

// 60 deg at the HS-311's 0.19 s/60: the slew from 10 to 40 deg runs at the
// no-load speed; the shaft then settles inside the dead band.
TEST(Servo, StepSlewsAtThePresetSpeedAndSettles) {
    Rig r;
    auto trace = run(r, 50, width_for(60));
    EXPECT_NEAR(reaches(trace, 40) - reaches(trace, 10), 0.19 / 2, 0.002);
    EXPECT_NEAR(r.servo.angle_deg(50 * kFrame), 60, 0.45);
    EXPECT_GT(reaches(trace, 59), 0.19);
    EXPECT_LT(reaches(trace, 59), 0.40);
}

TEST(Servo, LoadSlowsTheSlewByTheTorqueSpeedCurve) {
    Rig r;
    r.servo.set_load(0, r.servo.stall_newton_metres() / 2);
    auto trace = run(r, 100, width_for(60));
    EXPECT_NEAR(reaches(trace, 40) - reaches(trace, 10), 0.19, 0.004);
    // The P loop's droop: half the frame's drive holds half the stall
    // torque, an error of 0.5 * w0 * loop tau = 11.8 deg.
    EXPECT_NEAR(60 - r.servo.angle_deg(100 * kFrame), 0.5 * 60 / 0.19 * 0.075, 0.3);
}

TEST(Servo, WithoutPulsesALoadedServoCreeps) {
    Rig r;
    r.servo.set_load(0, r.servo.stall_newton_metres() / 4);
    EXPECT_NEAR(r.servo.speed_deg_s(10 * kFrame), -60 / 0.19 / 4, 1e-6);
}

// 1.0-2.0 V over -90..+90 deg (NE544 feedback pin); at rest the line is the
// pot voltage alone.
TEST(Servo, PotentiometerVoltageFollowsTheAngle) {
    Rig r;
    EXPECT_DOUBLE_EQ(r.line.voltage(0), 1.5);
    EXPECT_DOUBLE_EQ(r.line.resistance(), 2500);
    r.pulses(0, 50, width_for(-45));
    double deg = r.servo.angle_deg(50 * kFrame);
    EXPECT_NEAR(deg, -45, 0.45);
    EXPECT_NEAR(r.line.voltage(50 * kFrame), 1.5 + deg / 90 * 0.5, 1e-12);
}

// While moving, the drive current raises the line above the pot voltage for
// the drive's length; holding still without load, the line is the pot alone.
TEST(Servo, CurrentPulsesShowWhileMovingAndNotWhileHolding) {
    Rig r;
    r.pulses(0, 2, width_for(60));
    // 0.5 ms into the drive the motor is still near stall: about 0.3 A, 1 V/A.
    double pot = 1.5 + r.servo.angle_deg(kFrame + 2 * kPerMs) / 90 * 0.5;
    EXPECT_GT(r.line.voltage(kFrame + 2 * kPerMs) - pot, 0.02);
    r.pulses(2, 50, width_for(60));
    for (uint64_t c = 49 * kFrame; c < 50 * kFrame; c += 100) {
        ASSERT_EQ(r.servo.current_amps(c), 0) << c;
        ASSERT_DOUBLE_EQ(r.line.voltage(c), 1.5 + r.servo.angle_deg(c) / 90 * 0.5);
    }
}

TEST(Servo, SameInputsGiveTheSameTrajectory) {
    Rig a, b;
    for (Rig *r : {&a, &b}) {
        r->servo.set_load(0, 0.05);
        r->pulses(0, 30, width_for(30));
        r->pulses(30, 60, width_for(-70));
    }
    for (uint64_t c = 0; c < 60 * kFrame; c += 997)
        ASSERT_EQ(a.line.voltage(c), b.line.voltage(c)) << c;
}

TEST(Servo, EventsBeforeTheStateAreRefused) {
    Rig r;
    r.pulse(1, 1600);
    EXPECT_THROW(r.servo.set_load(kFrame, 0.1), std::logic_error);
    EXPECT_NO_THROW(r.servo.set_load(2 * kFrame, 0.1));
}

// A servo powered on away from the centre rests there until pulses come.
TEST(Servo, StartsAtRestAtItsInitialAngle) {
    Pin pwm{"RC0"};
    AnalogNet line{"servo"};
    Servo servo(hs311(), kTcyPs, pwm, line, -30);
    EXPECT_DOUBLE_EQ(servo.angle_deg(10 * kFrame), -30);
    EXPECT_DOUBLE_EQ(servo.speed_deg_s(10 * kFrame), 0);
    EXPECT_NEAR(line.voltage(0), 1.5 - 30.0 / 90 * 0.5, 1e-12);
}

TEST(ServoPresets, FileHasTheReferenceFigures) {
    auto p = load_servo_presets(PIC18_PLANT_DIR "/servos.conf");
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p.at("HS-645MG").stall_kgcm, 7.7);
    EXPECT_EQ(p.at("HS-5645MG").dead_band_us, 4);
    EXPECT_EQ(p.at("HS-425BB").sec_per_60deg, 0.21);
}

namespace {

std::string presets_error(const std::string &text) {
    std::istringstream in(text);
    try {
        read_servo_presets(in, "t.conf");
    } catch (const std::runtime_error &e) {
        return e.what();
    }
    return "no error";
}

} // namespace

// Each message names the file, the line, and the key or the line's text.
TEST(ServoPresets, BadKeysAndValuesNameTheirLine) {
    EXPECT_EQ(presets_error("stall_kgcm = 3\n"), "t.conf:1: key 'stall_kgcm' outside a [servo] section");
    EXPECT_EQ(presets_error("[A]\n# c\nstal_kgcm = 3\n"), "t.conf:3: unknown key 'stal_kgcm' in [A]");
    EXPECT_EQ(presets_error("[A]\nstall_kgcm = \"3\"\n"), "t.conf:2: stall_kgcm wants a finite number");
    EXPECT_EQ(presets_error("[A]\ndead_band_us = 4\n\n[B]\nstall_kgcm = inf\n"),
              "t.conf:5: stall_kgcm wants a finite number");
    EXPECT_EQ(presets_error("[A]\nfoo.bar = 1\n"), "t.conf:2: unknown key 'foo' in [A]");
    EXPECT_THROW(load_servo_presets("/nonexistent/servos.conf"), std::runtime_error);
}

// What is not TOML: toml++'s reason, after the file and line, before the
// line itself (which names the key).
TEST(ServoPresets, TomlErrorsQuoteTheLine) {
    auto starts_and_ends = [](const std::string &m, const std::string &start, const std::string &end) {
        return m.rfind(start, 0) == 0 && m.size() >= end.size() &&
               m.compare(m.size() - end.size(), end.size(), end) == 0;
    };
    std::string m = presets_error("[A]\nstall_kgcm = 3kg\n");
    EXPECT_TRUE(starts_and_ends(m, "t.conf:2: ", " in 'stall_kgcm = 3kg'")) << m;
    m = presets_error("[A]\nstall_kgcm 3\n");
    EXPECT_TRUE(starts_and_ends(m, "t.conf:2: ", " in 'stall_kgcm 3'")) << m;
    m = presets_error("# a\n[A\n");
    EXPECT_TRUE(starts_and_ends(m, "t.conf:2: ", " in '[A'")) << m;
    m = presets_error("[A]\nsec_per_60deg = 0.2\nsec_per_60deg = 0.3\n");
    EXPECT_TRUE(starts_and_ends(m, "t.conf:3: ", " in 'sec_per_60deg = 0.3'")) << m;
}

// Integers and floats alike; keys left out keep ServoSpec's defaults.
TEST(ServoPresets, NumbersOfEitherKindAndDefaults) {
    std::istringstream in("[A]\ndead_band_us = 6\nstall_kgcm = 4.5e0\n[B]\n");
    auto p = read_servo_presets(in, "t.conf");
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p.at("A").dead_band_us, 6);
    EXPECT_EQ(p.at("A").stall_kgcm, 4.5);
    EXPECT_EQ(p.at("A").centre_us, ServoSpec{}.centre_us);
    EXPECT_EQ(p.at("B").stall_kgcm, ServoSpec{}.stall_kgcm);
}

namespace {

double at(const AnalogNet::Piece &p, uint64_t c) {
    double s = static_cast<double>(c - p.origin);
    return p.a + p.b * s + p.k * std::exp(-s / p.lambda);
}

// Every drive the line gets, from its cycle on.
struct Drives {
    std::vector<std::pair<uint64_t, AnalogNet::Drive>> log;
    explicit Drives(AnalogNet &line) {
        log.emplace_back(0, line.current());
        line.listen([this, &line](uint64_t c) { log.emplace_back(c, line.current()); });
    }
};

} // namespace

// The line's closed form (decisions V11) is its wave at every whole cycle,
// each piece holding where it is asked for: through whole-frame drives and
// corrections, their chords at the drive's end, braking, and a load helping
// the motor past w0, whose current term changes sign within the drive (the
// kink: g = u - w/w0 goes from 1.5 at w = -w0/2 toward -0.5 as e^(-t/tau_m),
// crossing 0 at tau_m ln 4 = 14 ms into the first whole-frame drive up).
// A drive shorter than its frame has three pieces (driving, the chord,
// braking); the kink's has two driving pieces from the segment's start.
TEST(Servo, LinePiecesAreTheWaveAtWholeCycles) {
    Rig r;
    Drives d(r.line);
    r.pulses(0, 6, width_for(60));
    r.servo.set_load(6 * kFrame, -r.servo.stall_newton_metres() / 2);
    r.pulses(6, 12, width_for(-60));
    r.pulses(12, 30, width_for(60)); // the load helps: w passes w0, u - w/w0 < 0
    uint64_t most_pieces = 0, most_driving = 0;
    for (std::size_t i = 0; i + 1 < d.log.size(); ++i) {
        const auto &[from, drive] = d.log[i];
        uint64_t to = std::min<uint64_t>(d.log[i + 1].first, from + kFrame);
        uint64_t pieces = 0, driving = 0, until = from;
        for (uint64_t c = from; c < to; ++c) {
            AnalogNet::Piece p = drive.wave->piece(c);
            ASSERT_LE(p.origin, c);
            ASSERT_GT(p.until, c);
            ASSERT_NEAR(at(p, c), drive.at(c), 1e-12) << "drive " << i << " cycle " << c;
            if (c >= until) {
                ++pieces;
                driving += p.origin == from && p.until != std::numeric_limits<uint64_t>::max();
                until = p.until;
            }
        }
        most_pieces = std::max(most_pieces, pieces);
        most_driving = std::max(most_driving, driving);
    }
    EXPECT_EQ(most_pieces, 3u);
    EXPECT_EQ(most_driving, 2u);
}
