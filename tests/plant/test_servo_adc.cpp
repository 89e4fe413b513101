// The servo's line on AN0 of a PIC18F258 without firmware: a conversion
// reads the line at its sampling instant, pot plus current bump while the
// motor is driven, the pot alone once the servo holds.
#include "plant/servo.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pic18;
using namespace pic18::test;

namespace {

constexpr uint64_t kFrame = 200'000; // 20 ms at 40 MHz
constexpr uint8_t kAdon = 0x01, kGo = 0x04, kFosc64 = 0x80;

struct Bench {
    Mcu m{bare_config()};
    Pin pwm{"RC0"};
    Servo servo{load_servo_presets(PIC18_PLANT_DIR "/servos.conf").at("HS-311"), m.tcy_ps(), pwm, m.an(0)};
    Bench() { m.bus().write(sfr::ADCON1, 0xC0); } // right-justified, ADCS2, AN0 analog
    // Pulses of `us` in frames [from, to), the MCU kept at each edge.
    void pulses(uint64_t from, uint64_t to, double us) {
        for (uint64_t k = from; k < to; ++k) {
            m.run_until(k * kFrame);
            pwm.drive_external(k * kFrame, true);
            m.run_until(k * kFrame + static_cast<uint64_t>(us * 10));
            pwm.drive_external(k * kFrame + static_cast<uint64_t>(us * 10), false);
        }
    }
    uint16_t convert_at(uint64_t go) {
        write_at(m, go, sfr::ADCON0, kFosc64 | kAdon | kGo);
        m.run_until(go + m.adc().conversion_cycles());
        return static_cast<uint16_t>(m.bus().read(sfr::ADRESH) << 8 | m.bus().read(sfr::ADRESL));
    }
    static double code(double volts) { return std::floor(volts / 5 * 1024); }
};

} // namespace

TEST(ServoOnTheAdc, ConversionsReadTheLineAtTheirSamplingInstant) {
    Bench b;
    write_at(b.m, 10, sfr::ADCON0, kFosc64 | kAdon);
    b.pulses(0, 1, 1833.3); // +60 deg: a whole frame of drive
    uint64_t go = 100'000;  // 8 ms into the drive
    double line = b.servo.line_volts(go);
    double pot = 1.5 + b.servo.angle_deg(go) / 90 * 0.5;
    EXPECT_NEAR(b.convert_at(go), Bench::code(line), 1.0);
    EXPECT_GT(line - pot, 0.02);

    b.pulses(1, 40, 1833.3);
    go = 40 * kFrame;
    ASSERT_EQ(b.servo.current_amps(go), 0);
    EXPECT_NEAR(b.convert_at(go), Bench::code(1.5 + b.servo.angle_deg(go) / 90 * 0.5), 1.0);
    EXPECT_NEAR(b.convert_at(go + 1000), Bench::code(1.5 + 60.0 / 90 * 0.5), 2.0);
}
