// TRAJECTORY on the host: the cubic's endpoints, its zero velocity at both
// ends, its midpoint, free trajectories, and a new request interrupting a
// running trajectory from where it is.
#include "fake_database.h"
#include "fake_servo_request.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

constexpr int kLocomotion = 1;

// The reference positions of `ticks` calls to trajectory().
std::vector<int> run(int ticks) {
    std::vector<int> out;
    for (int k = 0; k < ticks; ++k) {
        trajectory();
        out.push_back(fake_requested(0));
    }
    return out;
}

// p0 + (p1 - p0) (3 s^2 - 2 s^3), s = t / T: the cubic with zero end velocities.
double cubic(double p0, double p1, double t, double T) {
    double s = t / T;
    return p0 + (p1 - p0) * (3 * s * s - 2 * s * s * s);
}

void start_at(int position) {
    fake_reset();
    fake_request(0, position, 0, kLocomotion);
    initTrajectory();
}

} // namespace

TEST(ControlTrajectory, CubicFollowsThePolynomialToItsEnd) {
    start_at(0);
    EXPECT_EQ(fake_requested(0), 0);
    fake_request(0, 40, 50, kLocomotion);
    std::vector<int> p = run(60);
    for (int t = 1; t <= 50; ++t)
        EXPECT_NEAR(p[static_cast<std::size_t>(t - 1)], cubic(0, 40, t, 50), 0.5 + 1e-9) << "tick " << t;
    EXPECT_EQ(p[24], 20); // midpoint
    for (int t = 50; t <= 60; ++t)
        EXPECT_EQ(p[static_cast<std::size_t>(t - 1)], 40) << "tick " << t;
    EXPECT_TRUE(fake_motion_fin(0));
}

TEST(ControlTrajectory, VelocityIsZeroAtBothEnds) {
    start_at(-30);
    fake_request(0, 50, 100, kLocomotion);
    std::vector<int> p = run(100);
    // 80 degrees in 100 ticks: 1.2 degrees per tick at the middle, nothing at the ends.
    EXPECT_EQ(p[0], -30);
    EXPECT_EQ(p[1], -30);
    EXPECT_EQ(p[98], 50);
    EXPECT_EQ(p[99], 50);
    EXPECT_GE(p[50] - p[49], 1);
}

TEST(ControlTrajectory, MotionFinishedOnlyAtTheEnd) {
    start_at(10);
    EXPECT_TRUE(fake_motion_fin(0));
    fake_request(0, -10, 5, kLocomotion);
    for (int t = 1; t < 5; ++t) {
        trajectory();
        EXPECT_FALSE(fake_motion_fin(0)) << "tick " << t;
    }
    trajectory();
    EXPECT_TRUE(fake_motion_fin(0));
    EXPECT_EQ(fake_requested(0), -10);
}

TEST(ControlTrajectory, ZeroDurationIsAFreeTraject) {
    start_at(0);
    fake_request(0, -75, 0, kLocomotion);
    trajectory();
    EXPECT_EQ(fake_requested(0), -75);
    EXPECT_TRUE(fake_motion_fin(0));
}

TEST(ControlTrajectory, NewRequestInterruptsFromTheCurrentReference) {
    start_at(0);
    fake_request(0, 40, 50, kLocomotion);
    std::vector<int> first = run(25);
    ASSERT_EQ(first.back(), 20);
    fake_request(0, -20, 10, kLocomotion);
    std::vector<int> second = run(10);
    for (int t = 1; t <= 10; ++t)
        EXPECT_NEAR(second[static_cast<std::size_t>(t - 1)], cubic(20, -20, t, 10), 0.5 + 1e-9) << "tick " << t;
    EXPECT_EQ(second.back(), -20);
}

TEST(ControlTrajectory, AnotherControlTypeRestartsButADurationAloneDoesNot) {
    start_at(0);
    fake_request(0, 40, 50, kLocomotion);
    run(25);
    // Same position, same control type, another duration: the running cubic goes on.
    fake_request(0, 40, 5, kLocomotion);
    std::vector<int> on = run(1);
    EXPECT_NEAR(on[0], cubic(0, 40, 26, 50), 0.5 + 1e-9);
    // Another control type: a new cubic from there to the same position.
    fake_request(0, 40, 4, 0);
    std::vector<int> restarted = run(4);
    EXPECT_NEAR(restarted[0], cubic(on[0], 40, 1, 4), 1.0);
    EXPECT_EQ(restarted[3], 40);
}

TEST(ControlTrajectory, ServosAreIndependent) {
    fake_reset();
    for (int i = 0; i < 3; ++i)
        fake_request(i, 0, 0, kLocomotion);
    initTrajectory();
    fake_request(1, 30, 10, kLocomotion);
    trajectory();
    EXPECT_EQ(fake_requested(0), 0);
    EXPECT_EQ(fake_requested(2), 0);
    EXPECT_TRUE(fake_motion_fin(0));
    EXPECT_FALSE(fake_motion_fin(1));
}
