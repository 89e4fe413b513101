// SERVO on the host against test doubles of PIC2 and the database: the
// calibration's arithmetic (the position law's offset, the 7-bit force
// offset), its sequence, and each controller's law tick by tick.
#include "fake_database.h"
#include "fake_pic2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

namespace {

constexpr int kNoControl = 0, kLocomotion = 1, kReaction = 2, kBalance = 3;

// PIC2's position law: degrees = ((adc * 225) >> 8) + offset.
int law(int adc, int offset) { return ((adc * 225) >> 8) + offset; }

// Calibrated at `targets` with steady lines, references at the targets,
// the controllers initialised: SERVO's state is the same for every test.
void start(std::array<int, 3> targets = {0, 0, 0}) {
    fake_reset();
    fake_pic2_reset();
    for (int i = 0; i < 3; ++i) {
        fake_request(i, targets[static_cast<std::size_t>(i)], 0, kNoControl);
        fake_set_servo_adc(i, 307, 307);
        fake_set_measured(i, targets[static_cast<std::size_t>(i)]);
    }
    for (int k = 0; k < 4; ++k)
        fake_set_special(k, 128);
    calibration();
    for (int i = 0; i < 3; ++i)
        servoRequest(static_cast<unsigned char>(i), static_cast<signed char>(targets[static_cast<std::size_t>(i)]));
    initController();
}

void control_type(int type) { fake_request(0, 0, 0, type); }

// Front pair 38 counts over the zero, rear pair 6: CoP y = (38 x 62.0 x 2 -
// 6 x 62.5 x 2) / 88 = (4 712 - 750) / 88 = 45.02 mm, 45 in 1 mm.
void front_heavy() {
    for (int k : {0, 1})
        fake_set_special(k, 128 + 38);
    for (int k : {2, 3})
        fake_set_special(k, 128 + 6);
}
constexpr int kCop = 45;

} // namespace

TEST(ServoCalibration, OffsetsMakeTheLawReadTheRequestedPositions) {
    fake_reset();
    fake_pic2_reset();
    std::array<int, 3> pos{0, 30, -45}, adc{307, 341, 256};
    for (int i = 0; i < 3; ++i) {
        fake_request(i, pos[static_cast<std::size_t>(i)], 0, kNoControl);
        fake_set_servo_adc(i, adc[static_cast<std::size_t>(i)], adc[static_cast<std::size_t>(i)]);
    }
    calibration();
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(fake_command(i), pos[static_cast<std::size_t>(i)]) << "servo " << i;
        EXPECT_EQ(law(adc[static_cast<std::size_t>(i)], fake_servo_offset(i)), pos[static_cast<std::size_t>(i)])
            << "servo " << i;
    }
}

// b = pos - floor(m x mean), mean = sum / 25 exactly: 13 odd ticks at 311,
// 12 even ones at 300 sum to 7643; 7643 x 225 / 25 / 256 = 268.7.
TEST(ServoCalibration, OffsetUsesTheMeanOfTwentyFivePeriods) {
    fake_reset();
    fake_pic2_reset();
    fake_request(0, 10, 0, kNoControl);
    fake_set_servo_adc(0, 300, 311);
    calibration();
    EXPECT_EQ(fake_servo_offset(0), 10 - 268);
}

// offset = 128 - round(mean): an unloaded sensor (0) needs 128, which no
// signed char holds; a full one (127) 1; 10/11 alternating (mean 10.52) 117.
TEST(ServoCalibration, ForceOffsetIs128MinusTheMeanReading) {
    start();
    fake_pic2_reset();
    std::array<std::array<int, 2>, 4> raw{{{0, 0}, {127, 127}, {64, 64}, {10, 11}}};
    for (int k = 0; k < 4; ++k)
        fake_set_force_raw(k, raw[static_cast<std::size_t>(k)][0], raw[static_cast<std::size_t>(k)][1]);
    calibration();
    std::array<int, 4> expected{128, 1, 64, 117};
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(fake_force_offset(k), expected[static_cast<std::size_t>(k)]) << "sensor " << k;
        // Every 7-bit reading plus the offset fits the 8-bit result.
        EXPECT_LE(127 + fake_force_offset(k), 255);
        EXPECT_GE(0 + fake_force_offset(k), 1);
    }
}

TEST(ServoCalibration, SettlesSamplesThenFillsTheFiltersHistory) {
    start();
    EXPECT_EQ(fake_waited_ms(), 2000);
    EXPECT_TRUE(fake_pwm_on());
    EXPECT_EQ(fake_ticks(), 25 + 3);
    EXPECT_EQ(fake_filter_on_tick(), 28);
    EXPECT_TRUE(fake_calibrated());
}

TEST(ServoControllers, OpenLoopSendsTheReference) {
    start();
    servoRequest(0, 33);
    servoRequest(2, -70);
    controller();
    EXPECT_EQ(fake_command(0), 33);
    EXPECT_EQ(fake_command(1), 0);
    EXPECT_EQ(fake_command(2), -70);
}

// The incremental PID against the law written out, with a servo that
// droops 3 degrees below its command, for 40 ticks; gains in 1/16.
TEST(ServoControllers, LocomotionPidFollowsTheIncrementalLaw) {
    start();
    const int kp = 8, ki = 4, kd = 2;
    fake_set_gains(0, kp, ki, kd, 1);
    control_type(kLocomotion);
    servoRequest(0, 20);
    int u16 = 0, e1 = 20, e2 = 20, measured = 0; // bumpless start: u from the last command, past errors now
    for (int k = 0; k < 40; ++k) {
        fake_set_measured(0, measured);
        controller();
        int e = 20 - measured;
        u16 = std::clamp(u16 + kp * (e - e1) + ki * e + kd * (e - 2 * e1 + e2), -1440, 1440);
        e2 = e1;
        e1 = e;
        int command = std::clamp((u16 + 8) >> 4, -90, 90);
        ASSERT_EQ(fake_command(0), command) << "tick " << k;
        measured = command - 3;
    }
    EXPECT_EQ(measured, 20);       // the integral took the droop out
    EXPECT_EQ(fake_command(1), 0); // PID off: open loop
}

TEST(ServoControllers, ReactionTurnsTheHipByTheLaw) {
    start();
    fake_set_gains(0, 4, 0, 0, 0);
    control_type(kReaction);
    front_heavy();
    for (int n = 1; n <= 20; ++n) {
        controller();
        ASSERT_EQ(fake_command(0), (n * ((4 * kCop) >> 4) + 8) >> 4) << "tick " << n;
        ASSERT_EQ(fake_command(1), 0);
    }
    // The rear loaded the same: back the other way.
    for (int k : {0, 1})
        fake_set_special(k, 128 + 6);
    for (int k : {2, 3})
        fake_set_special(k, 128 + 38);
    int before = fake_command(0);
    for (int n = 0; n < 10; ++n)
        controller();
    EXPECT_LT(fake_command(0), before);
}

TEST(ServoControllers, UnloadedFootHoldsTheBalance) {
    start({10, -20, 0});
    fake_set_gains(0, 200, 0, 0, 0);
    control_type(kReaction);
    for (int n = 0; n < 10; ++n)
        controller();
    EXPECT_EQ(fake_command(0), 10);
    control_type(kBalance);
    for (int n = 0; n < 10; ++n)
        controller();
    EXPECT_EQ(fake_command(0), 10);
    EXPECT_EQ(fake_command(1), -20);
}

// J^T at 0/0: j00 = 19000, j01 = 9500 (0.01 mm/rad); kp 4:
// hip (4 x 19000 x 45) >> 18 = 13, knee (4 x 9500 x 45) >> 18 = 6 a tick.
TEST(ServoControllers, JacobianMovesBothJointsByJTranspose) {
    start();
    fake_set_gains(0, 4, 0, 0, 0);
    fake_set_gains(1, 4, 0, 0, 0);
    control_type(kBalance);
    front_heavy();
    for (int n = 1; n <= 20; ++n) {
        controller();
        ASSERT_EQ(fake_command(0), (13 * n + 8) >> 4) << "tick " << n;
        ASSERT_EQ(fake_command(1), (6 * n + 8) >> 4) << "tick " << n;
        ASSERT_EQ(fake_command(2), 0);
    }
}

TEST(ServoControllers, VelocityIsLimitedToOneDegreeATick) {
    start();
    fake_set_gains(0, 200, 0, 0, 0);
    control_type(kReaction);
    front_heavy();
    for (int n = 1; n <= 30; ++n) {
        controller();
        ASSERT_EQ(fake_command(0), n) << "tick " << n;
    }
}

// A change of controller continues from the last command: no kick.
TEST(ServoControllers, SwitchingControllersIsBumpless) {
    start();
    servoRequest(0, 20);
    controller();
    ASSERT_EQ(fake_command(0), 20);
    servoRequest(0, 0); // the reference moves away: the balance keeps the command
    fake_set_gains(0, 4, 0, 0, 0);
    control_type(kReaction);
    controller();
    EXPECT_EQ(fake_command(0), 20);
    fake_set_gains(0, 8, 2, 0, 1);
    fake_set_measured(0, 20);
    control_type(kLocomotion);
    controller();
    EXPECT_EQ(fake_command(0), 20 + ((2 * -20 + 8) >> 4));
}
