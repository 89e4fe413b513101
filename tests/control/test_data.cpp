// DATA on the host: the centre of pressure against the plant's
// Leg::centre_of_pressure_mm for the same forces, and the Jacobian against
// a numeric derivative of the leg's forward kinematics (plant/leg.h's
// convention: a link at phi from hanging down points along (sin, -cos) phi).
#include "fake_database.h"
#include "plant/leg.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace pic18;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint64_t kTcyPs = 100'000;
// Force sensor counts per newton after the 7-bit reading: 0.25 V/N on an
// 8-bit 0..5 V reading (51.2 per volt) halved.
constexpr double kCountsPerNewton = 0.25 * 256 / 5 / 2;

struct LegOnTheBench {
    Pin hip_pwm{"RC0"}, knee_pwm{"RC1"};
    AnalogNet hip_line{"hip"}, knee_line{"knee"};
    ServoSpec spec = load_servo_presets(PIC18_PLANT_DIR "/servos.conf").at("HS-645MG");
    Servo hip{spec, kTcyPs, hip_pwm, hip_line}, knee{spec, kTcyPs, knee_pwm, knee_line};
    Leg leg{LegSpec{}, kTcyPs, hip, knee};
};

// Sensor readings 128 + counts; the leg gets the forces those counts stand for.
std::optional<Eigen::Vector2d> plant_cop(const std::array<int, 4> &counts) {
    LegOnTheBench bench;
    std::array<double, 4> newtons{};
    for (int i = 0; i < 4; ++i)
        newtons[static_cast<std::size_t>(i)] = std::max(counts[static_cast<std::size_t>(i)], 0) / kCountsPerNewton;
    bench.leg.set_foot_forces(0, newtons);
    return bench.leg.centre_of_pressure_mm(1);
}

bool firmware_cop(const std::array<int, 4> &counts, Eigen::Vector2d &mm) {
    fake_reset();
    for (int i = 0; i < 4; ++i)
        fake_set_special(i, 128 + counts[static_cast<std::size_t>(i)]);
    int x = 0, y = 0;
    bool loaded = fake_cop(&x, &y) != 0;
    mm = {static_cast<double>(x), static_cast<double>(y)};
    return loaded;
}

Eigen::Vector2d foot_mm(double q1, double q2) {
    auto down = [](double phi) { return Eigen::Vector2d{std::sin(phi), -std::cos(phi)}; };
    return 95 * down(q1) + 95 * down(q1 + q2);
}

} // namespace

TEST(ControlData, CentreOfPressureMatchesThePlants) {
    for (std::array<int, 4> counts :
         {std::array{20, 20, 20, 20}, std::array{40, 0, 0, 0}, std::array{0, 0, 0, 90}, std::array{10, 30, 50, 70},
          std::array{127, 3, 64, 1}, std::array{5, 60, -20, 0}}) {
        auto expected = plant_cop(counts);
        ASSERT_TRUE(expected.has_value());
        Eigen::Vector2d got;
        ASSERT_TRUE(firmware_cop(counts, got));
        // The firmware rounds to 1 mm.
        EXPECT_NEAR(got.x(), expected->x(), 0.501)
            << counts[0] << " " << counts[1] << " " << counts[2] << " " << counts[3];
        EXPECT_NEAR(got.y(), expected->y(), 0.501)
            << counts[0] << " " << counts[1] << " " << counts[2] << " " << counts[3];
    }
}

TEST(ControlData, UnloadedFootHasNoCentreOfPressure) {
    Eigen::Vector2d got;
    EXPECT_FALSE(plant_cop({0, 0, 0, 0}).has_value());
    EXPECT_FALSE(firmware_cop({0, 0, 0, 0}, got));
    // Readings under the calibrated zero (noise) count as no load.
    EXPECT_FALSE(firmware_cop({-1, -5, 0, -128}, got));
}

// j in 0.01 mm/rad from the 100 sin table: each of its two terms is off by
// under 1 % of 95 mm/rad, so 2 mm/rad in all.  Angles are the servos'
// -90..+90.
TEST(ControlData, JacobianIsTheDerivativeOfTheFootPosition) {
    for (auto [hip, knee] :
         {std::pair{0, 0}, {30, -45}, {-60, 90}, {90, 0}, {-20, 85}, {45, 45}, {-90, -90}, {90, 90}, {10, -75}}) {
        fake_reset();
        fake_set_angles(hip, knee);
        int j[2][2];
        fake_jacobian(j);
        double q1 = hip * kPi / 180, q2 = knee * kPi / 180, h = 1e-6;
        Eigen::Vector2d d1 = (foot_mm(q1 + h, q2) - foot_mm(q1 - h, q2)) / (2 * h);
        Eigen::Vector2d d2 = (foot_mm(q1, q2 + h) - foot_mm(q1, q2 - h)) / (2 * h);
        for (int r = 0; r < 2; ++r) {
            EXPECT_NEAR(j[r][0] / 100.0, d1(r), 2.0) << hip << "/" << knee << " row " << r;
            EXPECT_NEAR(j[r][1] / 100.0, d2(r), 2.0) << hip << "/" << knee << " row " << r;
        }
    }
}
