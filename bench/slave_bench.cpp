// Speed benchmark of one slave with its plant (boards/SlaveRig): the slave
// firmware, three servos, the leg, the multiplexer and the CAN bus with the
// master stand-in.  Two phases, each timed on its own: the start-up
// calibration (the first actuation packet, 2 s of settling, 25 sampled
// periods and 3 for the filters' history: 2.6 simulated seconds), then one simulated second of a
// trajectory under the locomotion PID (hip 0 -> 40 degrees in 50 ticks).
// Prints simulated cycles per wall second and the real-time factor, with
// spin-loop fast-forward on and off, then the main loop's work per period
// (RB0 high) under each controller.  Each speed figure is the fastest of
// five runs.  Not a test: wall-clock figures vary
// with the machine; the work per period is simulated time.
#include "boards/slave_rig.h"
#include "io/recorder.h"

#include "protocol.h"
#include "slave_pins.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

using namespace pic18;

namespace {

constexpr uint8_t kOn = ACT0_PWM_ON | ACT0_FILTER_ON;
constexpr double kCalibrationMs = 2600;

SlaveRigConfig config(bool spin_ff) {
    SlaveRigConfig c;
    c.firmware = SLAVE_FIRMWARE;
    c.spin_fast_forward = spin_ff;
    return c;
}

// Wall seconds to run the rig for `ms` simulated milliseconds.
double timed(SlaveRig &rig, double ms) {
    auto t0 = std::chrono::steady_clock::now();
    rig.run_for_ms(ms);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void calibrate(SlaveRig &rig, uint8_t control) { rig.master().actuate(rig.now(), 0, kOn | control, {0, 0, 0}); }

void pid_on(SlaveRig &rig) {
    rig.master().set_param(rig.now(), 0, PARAM_KP, {8, 8, 8});
    rig.master().set_param(rig.now(), 0, PARAM_KI, {2, 2, 2});
    rig.master().set_param(rig.now(), 0, PARAM_PIDON, {1, 1, 1});
}

struct Phases {
    double calibration_wall, trajectory_wall;
    uint64_t calibration_skipped, trajectory_skipped;
};

Phases speed(bool spin_ff) {
    SlaveRig rig(config(spin_ff));
    Phases p{};
    calibrate(rig, LOCOMOTION_CONTROL);
    p.calibration_wall = timed(rig, kCalibrationMs);
    p.calibration_skipped = rig.mcu().spin_skipped_cycles();
    pid_on(rig);
    rig.master().actuate(rig.now(), 0, kOn | LOCOMOTION_CONTROL, {40, 0, 0}, {50, 0, 0});
    p.trajectory_wall = timed(rig, 1000);
    p.trajectory_skipped = rig.mcu().spin_skipped_cycles() - p.calibration_skipped;
    return p;
}

void print_rate(const char *phase, bool spin_ff, double sim_ms, double wall, uint64_t skipped) {
    double cycles = sim_ms * 10000; // 40 MHz
    std::printf("%-22s %-8s %8.2f %12.3e %14.3e %10.1f %9.1f%%\n", phase, spin_ff ? "on" : "off", sim_ms / 1000, wall,
                cycles / wall, sim_ms / 1000 / wall, 100.0 * static_cast<double>(skipped) / cycles);
}

// The fastest of `runs` runs of each phase (the others carry the machine's noise).
void report_speed(bool spin_ff, int runs) {
    Phases best = speed(spin_ff);
    for (int i = 1; i < runs; ++i) {
        Phases p = speed(spin_ff);
        best.calibration_wall = std::min(best.calibration_wall, p.calibration_wall);
        best.trajectory_wall = std::min(best.trajectory_wall, p.trajectory_wall);
    }
    print_rate("calibration", spin_ff, kCalibrationMs, best.calibration_wall, best.calibration_skipped);
    print_rate("1 s trajectory + PID", spin_ff, 1000, best.trajectory_wall, best.trajectory_skipped);
}

// RB0's high times over one second of `control` after calibration, with the
// hip moving and the foot loaded unevenly so every controller has work.
void work_per_period(const char *name, uint8_t control) {
    SlaveRig rig(config(true));
    calibrate(rig, control);
    rig.run_for_ms(kCalibrationMs);
    pid_on(rig);
    rig.master().set_param(rig.now(), 0, PARAM_KP, {4, 4, 4});
    rig.master().actuate(rig.now(), 0, kOn | control, {40, 0, 0}, {50, 0, 0});
    rig.set_foot_forces(rig.now(), {6, 6, 1, 1});
    EdgeRecorder busy(rig.mcu().pin("RB" + std::to_string(PIN_BUSY_BIT)), "busy");
    rig.run_for_ms(1000);
    uint64_t most = 0, total = 0, n = 0, rise = 0;
    for (const Edge &e : busy.edges()) {
        if (e.level) {
            rise = e.cycle;
        } else if (rise) {
            most = std::max(most, e.cycle - rise);
            total += e.cycle - rise;
            ++n;
        }
    }
    std::printf("%-22s %8llu %10.0f %10llu %8.1f%%\n", name, static_cast<unsigned long long>(n),
                n ? static_cast<double>(total) / static_cast<double>(n) : 0.0, static_cast<unsigned long long>(most),
                100.0 * static_cast<double>(most) / 200000);
}

// The A/D's work on the servo lines per simulated second: conversions,
// settles over a function-of-time input, and the closed-form pieces followed
// in them (decisions A12).
void print_ad_work(const char *name, SlaveRig &rig, double seconds) {
    uint64_t conversions = 0, settles = 0, pieces = 0;
    for (int u = 0; u < rig.units(); ++u) {
        const Adc &a = rig.unit(u).mcu().adc();
        conversions += a.conversions();
        settles += a.continuous_settles();
        pieces += a.closed_pieces();
    }
    auto per_s = [seconds](uint64_t n) { return static_cast<double>(n) / seconds; };
    std::printf("%-22s %12.0f %12.0f %12.0f\n", name, per_s(conversions), per_s(settles), per_s(pieces));
}

// One unit through the speed phases (spin fast-forward on), then eight on
// one bus through the calibration, each unit actuated.
void ad_work() {
    SlaveRig one(config(true));
    calibrate(one, LOCOMOTION_CONTROL);
    one.run_for_ms(kCalibrationMs);
    pid_on(one);
    one.master().actuate(one.now(), 0, kOn | LOCOMOTION_CONTROL, {40, 0, 0}, {50, 0, 0});
    one.run_for_ms(1000);
    print_ad_work("one unit, 3.6 s", one, (kCalibrationMs + 1000) / 1000);
    SlaveRigConfig c = config(true);
    c.units = 8;
    SlaveRig eight(c);
    for (int u = 0; u < 8; ++u)
        eight.master().actuate(eight.now(), u, kOn | LOCOMOTION_CONTROL, {0, 0, 0});
    eight.run_for_ms(kCalibrationMs);
    print_ad_work("eight units, 2.6 s", eight, kCalibrationMs / 1000);
}

} // namespace

int main() {
    std::printf("one slave, its servos, leg and CAN bus at 40 MHz (10 M Tcy per simulated second)\n");
    std::printf("%-22s %-8s %8s %12s %14s %10s %10s\n", "phase", "spin-ff", "sim s", "wall s", "cycles/s", "real-time",
                "skipped");
    for (bool ff : {true, false})
        report_speed(ff, 5);
    std::printf("\nmain loop work per 20 ms period (RB0 high, Tcy; includes the ISRs that fall inside)\n");
    std::printf("%-22s %8s %10s %10s %9s\n", "controller", "periods", "mean", "max", "of 20 ms");
    work_per_period("open loop", NO_CONTROL);
    work_per_period("locomotion PID", LOCOMOTION_CONTROL);
    work_per_period("reaction", REACTION_CONTROL);
    work_per_period("Jacobian", BALANCE_CONTROL);
    std::printf("\nA/D work per simulated second on the servo lines (spin-ff on)\n");
    std::printf("%-22s %12s %12s %12s\n", "run", "conversions", "settles", "pieces");
    ad_work();
    return 0;
}
