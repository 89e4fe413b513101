// The slave firmware's control half in the loop on the slave rig: the
// master stand-in sends actuation packets, the simulated servos and leg
// answer through the multiplexer and the ADC.  Tolerances: docs/control.md
// (K15).  Times are simulated: the rig's cycles.
#include "boards/slave_rig.h"
#include "io/recorder.h"

#include "protocol.h"
#include "slave_pins.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pic18;

namespace {

constexpr int kScu = 0;
constexpr uint8_t kOn = ACT0_PWM_ON | ACT0_FILTER_ON;
constexpr double kTickMs = 20;
// calibration(): the first packet, 2 s of settling, 25 periods of samples
// and 3 to fill the filters' history, with a period to spare.
constexpr double kCalibrationMs = 2000 + 30 * kTickMs;
// A reported position against the shaft: the calibration takes the servo
// to be at its pulse's angle while it rests anywhere in half its dead band
// (0.72 degrees, HS-645MG), plus one ADC code (0.88 degrees) and the
// report's whole degrees (0.5): 2 degrees (docs/control.md, K15).
constexpr double kReadingTolerance = 2.0;

struct Bench {
    SlaveRig rig;
    explicit Bench(std::array<double, 3> initial_deg = {0, 0, 0}) : rig(config(initial_deg)) {}

    static SlaveRigConfig config(std::array<double, 3> initial_deg) {
        SlaveRigConfig c;
        c.firmware = SLAVE_FIRMWARE;
        c.scu_id = kScu;
        c.initial_deg = initial_deg;
        return c;
    }
    void actuate(uint8_t flags, std::array<int, 3> deg, std::array<int, 3> ticks = {0, 0, 0}) {
        rig.master().actuate(rig.now(), kScu, flags, deg, ticks);
    }
    void param(uint8_t which, std::array<int, 3> values) {
        rig.master().set_param(rig.now(), kScu, which, values);
        rig.run_for_ms(kTickMs);
    }
    // Sends the packet that starts calibration and runs until it is done.
    void calibrate(std::array<int, 3> deg, uint8_t control = NO_CONTROL) {
        rig.run_for_ms(100);
        actuate(kOn | control, deg);
        rig.run_for_ms(kCalibrationMs + 100);
    }
    // Runs until `packets` grows, resending with `send` each tick (the
    // slave answers the packet it received; a lost answer is retried).
    template <class Packets, class Send> void await(const Packets &packets, Send send) {
        std::size_t before = packets.size();
        for (int tries = 0; tries < 5 && packets.size() == before; ++tries) {
            send();
            for (int ms = 0; ms < kTickMs && packets.size() == before; ++ms)
                rig.run_for_ms(1);
        }
        ASSERT_GT(packets.size(), before) << "no answer from the slave";
    }
    // The answer to a repeat of the running packet: the positions reported.
    SensorPacket0 report(uint8_t flags, std::array<int, 3> deg, std::array<int, 3> ticks = {0, 0, 0}) {
        await(rig.master().sensor0(), [&] { actuate(flags, deg, ticks); });
        return rig.master().sensor0().back();
    }
    // The force sensors, in the answer to a harmless parameter packet.
    SensorPacket1 forces(std::array<int, 3> pid_on = {0, 0, 0}) {
        await(rig.master().sensor1(), [&] { rig.master().set_param(rig.now(), kScu, PARAM_PIDON, pid_on); });
        return rig.master().sensor1().back();
    }
    double angle(int i) { return rig.servo(i).angle_deg(rig.now()); }
};

// p0 + (p1 - p0) (3 s^2 - 2 s^3), s = t / T clamped to 0..1.
double cubic(double p0, double p1, double t, double T) {
    double s = std::clamp(t / T, 0.0, 1.0);
    return p0 + (p1 - p0) * (3 * s * s - 2 * s * s * s);
}

} // namespace

// Servos powered up away from the packet's positions are driven there;
// afterwards each servo's reported position is its shaft's angle, here and
// after moves elsewhere, and the unloaded foot reads the zero 128.
TEST(ControlLoop, CalibrationMakesReportedPositionsTheServosAngles) {
    Bench b({12, -20, 35});
    b.calibrate({0, 0, 30});
    SensorPacket0 s = b.report(kOn, {0, 0, 30});
    EXPECT_TRUE(s.state & STATE_CALIBRATED);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(s.position_deg[static_cast<std::size_t>(i)], b.angle(i), kReadingTolerance) << "servo " << i;
    for (std::array<int, 3> deg : {std::array{20, -30, -45}, std::array{-10, 40, 70}}) {
        b.actuate(kOn, deg);
        b.rig.run_for_ms(1500);
        s = b.report(kOn, deg);
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(s.position_deg[static_cast<std::size_t>(i)], b.angle(i), kReadingTolerance)
                << "servo " << i << " at " << deg[static_cast<std::size_t>(i)];
    }
    SensorPacket1 f = b.forces();
    for (int k = 0; k < 4; ++k)
        EXPECT_EQ(f.special[static_cast<std::size_t>(k)], 128) << "sensor " << k;
}

// Forces present during calibration are the zero; more force reads above it
// by the 7-bit reading's 6.4 counts per newton (0.25 V/N, 5 V, 8 bits halved).
TEST(ControlLoop, ForceOffsetsTakeTheLoadAtCalibrationAsZero) {
    Bench b;
    b.rig.set_foot_forces(0, {2, 4, 6, 8});
    b.calibrate({0, 0, 0});
    SensorPacket1 f = b.forces();
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(f.special[static_cast<std::size_t>(k)], 128, 1) << "sensor " << k;
    b.rig.set_foot_forces(b.rig.now(), {7, 4, 6, 8});
    b.rig.run_for_ms(3 * kTickMs);
    f = b.forces();
    EXPECT_NEAR(f.special[0], 128 + 5 * 6.4, 1.5);
    EXPECT_NEAR(f.special[1], 128, 1);
}

// 0 -> 40 degrees in 50 ticks on the unloaded third servo, open loop.  The
// shaft follows the cubic one tick of transport (the reference reaches the
// next pulse) and the servo's 75 ms first-order lag behind: at the cubic's
// 60 deg/s peak 1.2 + 4.5 degrees, so within 6 degrees of the cubic.  Of
// the cubic delayed by those 95 ms it stays within 2.5 degrees: the pulse's
// angle against the reference (about 1 degree) and half the HS-311's dead
// band (0.45).  It ends on the target within the same 1.5 degrees.
TEST(ControlLoop, CubicTrajectoryIsTrackedByTheServo) {
    constexpr double kLagTicks = (kTickMs + 75) / kTickMs;
    Bench b;
    b.calibrate({0, 0, 0});
    b.actuate(kOn, {0, 0, 40}, {0, 0, 50});
    uint64_t start = b.rig.now();
    double worst = 0, worst_delayed = 0;
    for (int k = 0; k < 75; ++k) {
        b.rig.run_for_ms(kTickMs);
        double t = static_cast<double>(b.rig.now() - start) / static_cast<double>(b.rig.cycles_per_ms()) / kTickMs;
        worst = std::max(worst, std::fabs(b.angle(2) - cubic(0, 40, t, 50)));
        worst_delayed = std::max(worst_delayed, std::fabs(b.angle(2) - cubic(0, 40, t - kLagTicks, 50)));
    }
    EXPECT_LT(worst, 6.0);
    EXPECT_LT(worst_delayed, 2.5);
    EXPECT_NEAR(b.angle(2), 40, 1.5);
    SensorPacket0 s = b.report(kOn, {0, 0, 40}, {0, 0, 50});
    EXPECT_TRUE(s.state & STATE_MOTION_FIN(2));
    EXPECT_NEAR(s.position_deg[2], 40, 1);
}

// The incremental PID on the hip, which carries the leg: open loop the
// servo's own P loop droops under gravity by about 10 degrees at 40
// degrees (decisions V3), the PID's integral takes the droop out.
TEST(ControlLoop, LocomotionPidReachesTheTargetUnderLoad) {
    std::array<double, 2> end{};
    for (int pid : {0, 1}) {
        Bench b;
        b.calibrate({0, 0, 0});
        b.param(PARAM_KP, {8, 0, 0}); // 0.5
        b.param(PARAM_KI, {2, 0, 0}); // 0.125
        b.param(PARAM_KD, {0, 0, 0});
        b.param(PARAM_PIDON, {pid, 0, 0});
        b.actuate(kOn | LOCOMOTION_CONTROL, {40, 0, 0}, {50, 0, 0});
        double highest = 0;
        for (int k = 0; k < 150; ++k) {
            b.rig.run_for_ms(kTickMs);
            highest = std::max(highest, b.angle(0));
        }
        end[static_cast<std::size_t>(pid)] = b.angle(0);
        if (pid)
            EXPECT_LT(highest, 42.0) << "overshoot";
    }
    EXPECT_LT(end[0], 35.0) << "open loop droops";
    EXPECT_NEAR(end[1], 40.0, 1.5);
}

namespace {

// Foot forces with the front pair (y = +62.0 mm) or the rear pair
// (y = -62.5 mm) at 6 N and the other at 1 N: the CoP (12 x 62.0 - 2 x 62.5)
// / 14 = 44.2 mm ahead of or (12 x 62.5 - 2 x 62.0) / 14 = 44.7 mm behind
// the foot's centre.
constexpr std::array<double, 4> kFrontHeavy{6, 6, 1, 1}, kRearHeavy{1, 1, 6, 6};
constexpr double kCopForwardMm = (12 * 62.0 - 2 * 62.5) / 14;

// Commanded hip and knee angles' rates (degrees per second) over one
// second of a balance controller with `forces` on the foot.
std::array<double, 2> balance_rates(uint8_t control, int kp, const std::array<double, 4> &forces) {
    Bench b;
    b.calibrate({0, 0, 0});
    b.param(PARAM_KP, {kp, kp, 0});
    b.actuate(kOn | control, {0, 0, 0});
    b.rig.run_for_ms(5 * kTickMs);
    b.rig.set_foot_forces(b.rig.now(), forces);
    b.rig.run_for_ms(5 * kTickMs);
    std::array<double, 2> from{b.rig.servo(0).commanded_deg(), b.rig.servo(1).commanded_deg()};
    b.rig.run_for_ms(1000);
    return {b.rig.servo(0).commanded_deg() - from[0], b.rig.servo(1).commanded_deg() - from[1]};
}

} // namespace

// reactionControl: the hip turns at kp/16 x the CoP (1 mm) sixteenths of
// a degree per tick, towards the loaded side; the knee holds.
TEST(ControlLoop, ReactionControlTurnsTheHipTowardsTheCentreOfPressure) {
    double expected = 4 * kCopForwardMm / 16 / 16 * 50; // kp 4: 34.5 degrees per second
    std::array<double, 2> front = balance_rates(REACTION_CONTROL, 4, kFrontHeavy);
    std::array<double, 2> rear = balance_rates(REACTION_CONTROL, 4, kRearHeavy);
    EXPECT_NEAR(front[0], expected, 0.2 * expected);
    EXPECT_NEAR(rear[0], -expected, 0.2 * expected);
    EXPECT_NEAR(front[1], 0, 0.5);
    EXPECT_NEAR(rear[1], 0, 0.5);
    std::array<double, 2> even = balance_rates(REACTION_CONTROL, 4, {3, 3, 3, 3});
    EXPECT_NEAR(even[0], 0, 0.5);
}

// jacobianControl: J^T moves both joints; with the leg straight d x / d q
// is 190 mm/rad at the hip and 95 at the knee, so the hip turns twice as fast.
TEST(ControlLoop, JacobianControlMovesBothJointsTowardsTheCentreOfPressure) {
    std::array<double, 2> front = balance_rates(BALANCE_CONTROL, 4, kFrontHeavy);
    std::array<double, 2> rear = balance_rates(BALANCE_CONTROL, 4, kRearHeavy);
    EXPECT_GT(front[0], 10);
    EXPECT_GT(front[1], 5);
    EXPECT_LT(rear[0], -10);
    EXPECT_LT(rear[1], -5);
    EXPECT_NEAR(front[0] / front[1], 2.0, 0.4);
}

// applyVelocity's limiter: a gain far too high still turns at most one
// degree per tick, 50 degrees per second.
TEST(ControlLoop, BalanceVelocityIsLimited) {
    std::array<double, 2> fast = balance_rates(REACTION_CONTROL, 200, kFrontHeavy);
    EXPECT_GT(fast[0], 40);
    EXPECT_LT(fast[0], 52);
}

// The main loop's work per period (RB0 high: trajectory, controller,
// checkCan and the ISRs that fall inside) stays under a quarter of the 20 ms
// period with every controller busy (a trajectory running, the foot loaded
// unevenly, PID on), and deadlineError stays clear.  Measured figures:
// docs/control.md (K16).
TEST(ControlLoop, EveryControllersWorkFitsAQuarterOfThePeriod) {
    constexpr uint64_t kQuarterPeriod = 200'000 / 4;
    for (uint8_t control : {NO_CONTROL, LOCOMOTION_CONTROL, REACTION_CONTROL, BALANCE_CONTROL}) {
        Bench b;
        b.calibrate({0, 0, 0}, control);
        b.param(PARAM_KP, {4, 4, 4});
        b.param(PARAM_KI, {2, 2, 2});
        b.param(PARAM_PIDON, {1, 1, 1});
        b.actuate(kOn | control, {40, 0, 0}, {50, 0, 0});
        b.rig.set_foot_forces(b.rig.now(), kFrontHeavy);
        EdgeRecorder busy(b.rig.mcu().pin("RB" + std::to_string(PIN_BUSY_BIT)), "busy");
        b.rig.run_for_ms(1000);
        uint64_t rise = 0, most = 0;
        int periods = 0;
        for (const Edge &e : busy.edges()) {
            if (e.level) {
                rise = e.cycle;
            } else if (rise) {
                most = std::max(most, e.cycle - rise);
                ++periods;
            }
        }
        EXPECT_GE(periods, 49) << "control type " << int(control);
        EXPECT_LT(most, kQuarterPeriod) << "control type " << int(control);
        SensorPacket0 s = b.report(kOn | control, {40, 0, 0}, {50, 0, 0});
        EXPECT_FALSE(s.state & STATE_DEADLINE_ERROR) << "control type " << int(control);
    }
}
