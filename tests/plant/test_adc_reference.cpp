// The A/D following a servo line in closed form (docs/decisions.md A12),
// against the algorithm it had before: the piecewise-linear integration of
// decisions A6, kept here verbatim as the reference, replayed over the same
// drives and conversion instants.  A6 keeps every piece within 1 uV of the
// line, so the two hold voltages agree within that at every conversion, and
// the codes agree wherever the reference is not within it of a code's edge.
// The moves cover whole-frame drives, short corrections whose drive ends
// fall inside the settling windows, braking, a load that makes the servo
// creep and one that helps it (the current term's kink).
#include "plant/servo.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

using namespace pic18;
using namespace pic18::test;

namespace {

constexpr uint64_t kFrame = 200'000; // 20 ms at 40 MHz
constexpr uint64_t kAdonAt = 10;
constexpr uint64_t kGoEvery = 1'111; // Tcy, not a divisor of the frame
constexpr uint8_t kAdon = 0x01, kGo = 0x04, kFosc64 = 0x80;

// The reference: decisions A6 as implemented before A11 and A12.
double follow_ramp(double v0, double a, double b, double cycles, double tau) {
    return a + b * (cycles - tau) + (v0 - a + b * tau) * std::exp(-cycles / tau);
}

bool straight(const AnalogNet::Drive &drive, uint64_t c, uint64_t n, double v_from, double v_end) {
    for (uint64_t k = 1; k < 4; ++k) {
        uint64_t x = k * n / 4;
        double chord = v_from + (v_end - v_from) * static_cast<double>(x) / static_cast<double>(n);
        if (std::abs(drive.at(c + x) - chord) > Adc::kRampTolerance)
            return false;
    }
    return true;
}

struct Reference {
    double v = 0;
    uint64_t settled = kAdonAt;
    uint64_t halvings = 0;

    void settle(uint64_t to, const AnalogNet::Drive &drive, uint64_t tcy_ps) {
        if (to <= settled)
            return;
        double tau = Adc::kCHold * (Adc::kRic + Adc::kRss + drive.ohms) / (static_cast<double>(tcy_ps) * 1e-12);
        uint64_t from = settled;
        uint64_t memory = static_cast<uint64_t>(40 * tau) + 1;
        if (to - from > memory)
            from = to - memory;
        uint64_t piece = std::max<uint64_t>(1, static_cast<uint64_t>(4 * tau));
        double v_from = drive.at(from);
        for (uint64_t c = from; c < to;) {
            uint64_t n = std::min(piece, to - c);
            double v_end = drive.at(c + n);
            while (n > 1 && !straight(drive, c, n, v_from, v_end)) {
                n /= 2;
                v_end = drive.at(c + n);
                ++halvings;
            }
            v = follow_ramp(v, v_from, (v_end - v_from) / static_cast<double>(n), static_cast<double>(n), tau);
            c += n;
            v_from = v_end;
        }
        settled = to;
    }
};

// What happened on AN0, in order: a new drive from `cycle` on, or a GO there
// with the hold voltage it sampled and the code it gave.
struct Entry {
    uint64_t cycle;
    AnalogNet::Drive drive; // a change
    bool go;
    double hold;
    uint16_t code;
};

struct Bench {
    Mcu m{bare_config()};
    Pin pwm{"RC0"};
    Servo servo{load_servo_presets(PIC18_PLANT_DIR "/servos.conf").at("HS-311"), m.tcy_ps(), pwm, m.an(0)};
    std::vector<Entry> log;
    uint64_t next_go = 500;

    Bench() {
        m.bus().write(sfr::ADCON1, 0xC0); // right-justified, ADCS2, AN0 analog
        log.push_back({0, m.an(0).current(), false, 0, 0});
        m.an(0).listen([this](uint64_t c) { log.push_back({c, m.an(0).current(), false, 0, 0}); });
        write_at(m, kAdonAt, sfr::ADCON0, kFosc64 | kAdon);
    }
    // The conversions due every kGoEvery that end before `cycle`, each read
    // back; one due while a pulse edge was being driven starts after it.
    void convert_until(uint64_t cycle) {
        for (; next_go + m.adc().conversion_cycles() < cycle; next_go += kGoEvery) {
            uint64_t go = std::max(next_go, m.now());
            write_at(m, go, sfr::ADCON0, kFosc64 | kAdon | kGo);
            double hold = m.adc().hold_voltage();
            m.run_until(go + m.adc().conversion_cycles());
            auto code = static_cast<uint16_t>(m.bus().read(sfr::ADRESH) << 8 | m.bus().read(sfr::ADRESL));
            log.push_back({go, {}, true, hold, code});
        }
    }
    // Pulses of `us` in frames [from, to), conversions in between.
    void pulses(uint64_t from, uint64_t to, double us) {
        for (uint64_t k = from; k < to; ++k) {
            uint64_t fall = k * kFrame + static_cast<uint64_t>(us * 10);
            convert_until(k * kFrame);
            m.run_until(k * kFrame);
            pwm.drive_external(k * kFrame, true);
            convert_until(fall);
            m.run_until(fall);
            pwm.drive_external(fall, false);
        }
        convert_until(to * kFrame);
    }
};

} // namespace

TEST(AdcReference, ServoLineConversionsMatchTheOldIntegration) {
    Bench b;
    b.pulses(0, 4, 1833.3); // +60 deg: whole-frame drives, then corrections
    b.pulses(4, 8, 1833.3);
    b.m.run_until(8 * kFrame);
    b.servo.set_load(8 * kFrame, 0.1); // 0.1 N m of the 0.294 stall: droop and creep
    b.pulses(8, 12, 1333.3);           // -30 deg against it
    b.m.run_until(12 * kFrame);
    b.servo.set_load(12 * kFrame, -0.1); // helping: the drive overshoots w0
    b.pulses(12, 16, 1722.2);            // +40 deg with it
    b.convert_until(16 * kFrame);

    Reference ref;
    AnalogNet::Drive drive;
    uint64_t conversions = 0, near_edge = 0;
    double worst = 0;
    for (const Entry &e : b.log) {
        if (!e.go) {
            ref.settle(e.cycle, drive, b.m.tcy_ps());
            drive = e.drive;
            continue;
        }
        ref.settle(e.cycle, drive, b.m.tcy_ps());
        worst = std::max(worst, std::abs(e.hold - ref.v));
        ASSERT_NEAR(e.hold, ref.v, Adc::kRampTolerance) << "GO at " << e.cycle;
        double lsb = ref.v / 5 * 1024, edge = std::round(lsb);
        if (std::abs(lsb - edge) * 5 / 1024 <= Adc::kRampTolerance)
            ++near_edge;
        else
            ASSERT_EQ(e.code, static_cast<uint16_t>(std::floor(lsb))) << "GO at " << e.cycle;
        ref.settled = e.cycle + b.m.adc().conversion_cycles(); // CHOLD disconnected meanwhile
        ++conversions;
    }
    // 16 frames of 200 000 Tcy, a GO every 1 111 from 500, the last one done
    // (193 Tcy) before 3 200 000: GO 500 + 2879 x 1111: 2 880 conversions.
    EXPECT_EQ(conversions, 2880u);
    // The reference halved its pieces around the drives' ends, where the
    // line bends most; the closed form took one piece or a few per settle.
    EXPECT_GT(ref.halvings, 0u);
    EXPECT_GT(b.m.adc().closed_pieces(), 0u);
    EXPECT_EQ(b.m.adc().wave_evaluations(), 0u);
    std::printf("worst hold difference %.3g V, %llu of %llu conversions within 1 uV of a code's edge\n", worst,
                static_cast<unsigned long long>(near_edge), static_cast<unsigned long long>(conversions));
}
