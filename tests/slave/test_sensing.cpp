// Servo sensing through the multiplexer (docs/slave-firmware.md, F5-F8):
// positions reported in sensor packet 0 against the simulated servos'
// angles, with the nominal settling and with variants that select the
// servo only ADC_SETTLE_TCY before the conversion starts.
#include "slave_support.h"

#include "pic18/sfr_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace pic18;
using namespace pic18::test;

namespace {

struct Reading {
    std::array<int, 3> reported;
    std::array<double, 3> actual;
    uint8_t state;
};

// Calibrated with all three servos at 0 degrees (one voltage on every
// line, so settling cannot bias the offsets), then moved apart; the reply
// to a packet sent after they settled.
Reading read_after_move(const std::string &firmware, std::array<int, 3> deg) {
    SlaveRig rig(rig_config(firmware));
    rig.master().actuate(0, 0, kOpenLoop, {0, 0, 0});
    rig.run_for_ms(kCalibratedMs);
    rig.master().actuate(rig.now(), 0, kOpenLoop, deg);
    rig.run_for_ms(1500);
    rig.master().actuate(rig.now(), 0, kOpenLoop, deg);
    rig.run_for_ms(5);
    auto s0 = rig.master().last_sensor0(0);
    EXPECT_TRUE(s0.has_value());
    Reading r{};
    if (!s0)
        return r;
    r.reported = s0->position_deg;
    r.state = s0->state;
    for (int i = 0; i < 3; ++i)
        r.actual[static_cast<std::size_t>(i)] = rig.servo(i).angle_deg(s0->cycle);
    return r;
}

double worst_error(const Reading &r) {
    double worst = 0;
    for (std::size_t i = 0; i < 3; ++i)
        worst = std::max(worst, std::fabs(r.reported[i] - r.actual[i]));
    return worst;
}

} // namespace

// Nominal: the next servo is selected by the ADC interrupt, ~180 us before
// its conversion; each line reads within the converter's 0.88-degree LSb.
TEST(SlaveSensing, NominalSettlingReadsTheServosWithinOneDegree) {
    Reading r = read_after_move("slave_nominal", {-45, 30, 60});
    EXPECT_TRUE(r.state & STATE_CALIBRATED);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(r.reported[i], r.actual[i], 1.0) << "servo " << i;
    RecordProperty("nominal_worst_error_deg", std::to_string(worst_error(r)));
}

// Selected only ADC_SETTLE_TCY before GO, a line still carries part of the
// previous one on the hold capacitor (tau = 120 pF x 10.6 kOhm = 12.7 Tcy):
// servo 1 after servo 0 (-45) and servo 2 after servo 1 (+30) read low,
// and the period's minimum keeps the low reading.  The error shrinks as the
// settling grows and is gone at 20 us.
TEST(SlaveSensing, ShortSettlingReadsAWrongPosition) {
    const std::array<int, 3> deg{-45, 30, 60};
    Reading s10 = read_after_move("slave_settle10", deg);
    Reading s20 = read_after_move("slave_settle20", deg);
    Reading s40 = read_after_move("slave_settle40", deg);
    Reading s200 = read_after_move("slave_settle200", deg);
    EXPECT_GT(worst_error(s10), 30.0);
    EXPECT_GT(worst_error(s20), 10.0);
    EXPECT_GT(worst_error(s40), 2.0);
    EXPECT_LT(worst_error(s200), 1.0);
    EXPECT_GT(worst_error(s10), worst_error(s20));
    EXPECT_GT(worst_error(s20), worst_error(s40));
    for (const Reading *r : {&s10, &s20, &s40})
        for (std::size_t i = 1; i < 3; ++i)
            EXPECT_LT(r->reported[i], r->actual[i] - 1.0) << "servo " << i << " reads low";
    RecordProperty("settle_10_20_40_200_worst_error_deg",
                   std::to_string(worst_error(s10)) + " " + std::to_string(worst_error(s20)) + " " +
                       std::to_string(worst_error(s40)) + " " + std::to_string(worst_error(s200)));
}

// The sensing window (F5): 87 conversions a period, the servo lines in
// turn, each exactly 2000 Tcy after the previous one from 2.5 ms after the
// rise to 19.7 ms; the force sensors' four just after the pulse phase; no
// conversion inside the fall zone.
TEST(SlaveSensing, ConversionsKeepOutOfThePulsePhase) {
    SlaveRig rig(rig_config("slave_nominal"));
    rig.master().actuate(0, 0, kOpenLoop, {-45, 30, 60});
    rig.run_for_ms(200);
    PwmRecorders rec(rig);
    struct Go {
        uint64_t cycle;
        int input;
    };
    std::vector<Go> gos;
    auto input = std::make_shared<int>(0);
    Mcu &m = rig.mcu();
    m.bus().set_tracer([&m, &gos, input](const SfrAccess &a) {
        if (a.write && a.addr == sfr::LATC)
            *input = (a.value & PIN_MUX_MASK) >> PIN_MUX_SHIFT;
        else if (a.write && a.addr == sfr::ADCON0 && (a.value & 0x04))
            gos.push_back({m.now(), *input});
    });
    rig.run_for_ms(60);
    m.bus().set_tracer(nullptr);
    auto p = pulses(rec[2]); // +60 degrees: the last fall of each period
    ASSERT_GE(p.size(), 3u);
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
        uint64_t rise = p[k].rise, next = p[k + 1].rise;
        std::vector<Go> servo, force;
        for (const Go &g : gos)
            if (g.cycle > rise && g.cycle < next)
                (g.input < 3 ? servo : force).push_back(g);
        ASSERT_EQ(servo.size(), 87u);
        ASSERT_EQ(force.size(), 4u);
        for (std::size_t j = 0; j < servo.size(); ++j) {
            EXPECT_EQ(servo[j].input, static_cast<int>(j % 3));
            if (j) {
                EXPECT_EQ(servo[j].cycle - servo[j - 1].cycle, 2000u) << "conversion " << j;
            }
        }
        EXPECT_GE(servo.front().cycle - rise, 25000u);
        EXPECT_EQ(servo.back().cycle - servo.front().cycle, 86u * 2000u);
        EXPECT_GT(next - servo.back().cycle, 2000u) << "the last conversion ends before the rise";
        for (int i = 0; i < 4; ++i)
            EXPECT_EQ(force[static_cast<std::size_t>(i)].input, 3 + i);
        EXPECT_GT(force.front().cycle, rise + 20040u);
        EXPECT_LT(force.back().cycle + 2000, servo.front().cycle) << "servo 0 settles 200 us first";
    }
}

// The current (F8): samples above the last minimum by the threshold count
// the drive's bump on the line.  A servo starting a move is driven the whole
// period (the plant's bump is largest at the start of a drive, decisions
// V5); one holding still is not driven at all.
TEST(SlaveSensing, CurrentShowsWhenAMoveStartsAndNotWhileHolding) {
    SlaveRig rig(rig_config("slave_nominal"));
    rig.master().actuate(0, 0, kOpenLoop, {0, 0, 0});
    rig.run_for_ms(kCalibratedMs);
    rig.master().actuate(rig.now(), 0, kOpenLoop, {0, 0, 0});
    rig.run_for_ms(60);
    auto holding = rig.master().last_sensor0(0);
    ASSERT_TRUE(holding.has_value());
    for (int i = 0; i < 3; ++i)
        EXPECT_LE(holding->current[static_cast<std::size_t>(i)], 5) << "servo " << i << " holding";
    std::array<int, 3> peak{0, 0, 0};
    for (int k = 0; k < 8; ++k) {
        rig.master().actuate(rig.now(), 0, kOpenLoop, {-60, 60, 0});
        rig.run_for_ms(21);
        auto s = rig.master().last_sensor0(0);
        ASSERT_TRUE(s.has_value());
        for (std::size_t i = 0; i < 3; ++i)
            peak[i] = std::max(peak[i], s->current[i]);
    }
    EXPECT_GE(peak[0], 40);
    EXPECT_GE(peak[1], 40);
    EXPECT_LE(peak[2], 5) << "servo 2 keeps holding";
}
