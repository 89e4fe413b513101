// The two-link leg: gravity torques against hand-computed values, the foot
// sensors and the centre of pressure, and the hip servo holding the leg
// against gravity with its P loop's droop.
#include "plant/leg.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pic18;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;
constexpr uint64_t kTcyPs = 100'000; // 40 MHz
constexpr uint64_t kFrame = 200'000; // 20 ms

Eigen::Vector2d deg(double a, double b) { return {a * kPi / 180, b * kPi / 180}; }

struct Rig {
    Pin hip_pwm{"RC0"}, knee_pwm{"RC1"};
    AnalogNet hip_line{"hip"}, knee_line{"knee"};
    ServoSpec spec = load_servo_presets(PIC18_PLANT_DIR "/servos.conf").at("HS-5645MG");
    Servo hip{spec, kTcyPs, hip_pwm, hip_line}, knee{spec, kTcyPs, knee_pwm, knee_line};
    Leg leg{LegSpec{}, kTcyPs, hip, knee};
    // Both servos get `hip_us` / `knee_us` pulses each frame; the leg is
    // advanced to each edge first.
    void frames(uint64_t from, uint64_t to, double hip_us, double knee_us) {
        for (uint64_t k = from; k < to; ++k) {
            uint64_t t = k * kFrame;
            leg.advance_to(t);
            hip_pwm.drive_external(t, true);
            knee_pwm.drive_external(t, true);
            for (auto [pin, us] : {std::pair{&hip_pwm, hip_us}, std::pair{&knee_pwm, knee_us}}) {
                leg.advance_to(t + static_cast<uint64_t>(us * 10));
                pin->drive_external(t + static_cast<uint64_t>(us * 10), false);
            }
        }
        leg.advance_to(to * kFrame);
    }
};

} // namespace

// Leg forward and horizontal: hip carries both links' moments,
// g m (r + (L + r)) = 9.80665 * 0.45 * 0.189; knee g m r = 9.80665 * 0.45 * 0.047.
TEST(Leg, GravityTorqueWithTheLegHorizontal) {
    Eigen::Vector2d tau = Leg::gravity_torques(LegSpec{}, deg(90, 0));
    EXPECT_NEAR(tau(0), -0.834056, 1e-6);
    EXPECT_NEAR(tau(1), -0.207411, 1e-6);
}

// Thigh hanging, shank forward: both joints carry the shank's moment g m r.
TEST(Leg, GravityTorqueWithTheKneeBent) {
    Eigen::Vector2d tau = Leg::gravity_torques(LegSpec{}, deg(0, 90));
    EXPECT_NEAR(tau(0), -0.207411, 1e-6);
    EXPECT_NEAR(tau(1), -0.207411, 1e-6);
    EXPECT_NEAR(Leg::gravity_torques(LegSpec{}, deg(0, 0)).norm(), 0, 1e-12);
}

// 1, 2, 3, 4 N on FL, FR, RL, RR:
// x = (-32.5*1 + 32*2 - 35*3 + 34*4) / 10 = 6.25 mm,
// y = (62*1 + 62*2 - 62.5*3 - 62.5*4) / 10 = (186 - 437.5) / 10 = -25.15 mm.
TEST(Leg, CentreOfPressureFromFourSensors) {
    Rig r;
    EXPECT_FALSE(r.leg.centre_of_pressure_mm(0).has_value());
    r.leg.set_foot_forces(100, {1, 2, 3, 4});
    EXPECT_DOUBLE_EQ(r.leg.sensor(3).voltage(100), 1.0); // 0.25 V/N
    auto cop = r.leg.centre_of_pressure_mm(100);
    ASSERT_TRUE(cop.has_value());
    EXPECT_NEAR((*cop)(0), 6.25, 1e-9);
    EXPECT_NEAR((*cop)(1), -25.15, 1e-9);
    r.leg.set_foot_forces(200, {0, 0, 0, 40}); // 10 V clips at the 5 V supply
    EXPECT_DOUBLE_EQ(r.leg.sensor(3).voltage(200), 5.0);
}

// Hip commanded to 45 deg with the knee commanded straight: each joint holds where its
// drive balances gravity, droop = (tau_g / Tstall) * w0 * loop tau.
TEST(Leg, HipHoldsAgainstGravityWithItsDroop) {
    Rig r;
    r.frames(0, 100, 1750, 1500);
    double a = r.hip.angle_deg(100 * kFrame), b = r.knee.angle_deg(100 * kFrame);
    Eigen::Vector2d droop =
        -Leg::gravity_torques(LegSpec{}, deg(a, b)) / r.hip.stall_newton_metres() * (60 / 0.23) * 0.075;
    EXPECT_GT(45 - a, 5);
    EXPECT_NEAR(45 - a, droop(0), 0.5);
    EXPECT_NEAR(0 - b, droop(1), 0.5); // the shank's weight on the knee
}

TEST(Leg, SameInputsGiveTheSameMotion) {
    Rig a, b;
    a.frames(0, 40, 1750, 1300);
    b.frames(0, 40, 1750, 1300);
    EXPECT_EQ(a.hip.angle_deg(40 * kFrame), b.hip.angle_deg(40 * kFrame));
    EXPECT_EQ(a.knee_line.voltage(40 * kFrame), b.knee_line.voltage(40 * kFrame));
}
