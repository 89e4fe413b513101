// Speed benchmark of the whole robot (boards/Robot: the master firmware,
// eight slave units on the body, the CAN bus) under a PC's full polling
// load: APPLYJOINT 0 0 0 to every unit (their calibration), then READJOINT
// positions and currents of every unit and READSPECIAL of both feet, round
// robin, each command sent at the 1 ms step after the last reply (as
// phua-sim's pty does, decisions H2).  Prints, for the 4 simulated seconds
// after a 3 s warm-up, with spin-loop fast-forward on and off: simulated
// cycles per wall second (all nine MCUs), the real-time factor, and per
// simulated second the lock-step windows (and those the calling thread ran
// alone, decisions J2), fiber switches, parked spin
// loops, CAN frames and those taken at once, and the PC's exchanges; then
// the host time per MCU-second by area (firmware, core, peripherals, plant,
// bus) from one more run with kernel/host_time's accounting on.  Each speed
// the fastest of three runs.  Arguments: on|off|both (fast-forward) and the
// host threads.
// Not a test: wall-clock figures vary with the machine.
#include "boards/robot.h"
#include "io/serial_line.h"
#include "kernel/host_time.h"

#include "serial_protocol.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace pic18;

namespace {

constexpr double kWarmupS = 3, kMeasuredS = 4;

// The commands of one round: every unit's positions and currents, both feet.
std::vector<std::array<uint8_t, SERIAL_FRAME_BYTES>> round_of_reads() {
    std::vector<std::array<uint8_t, SERIAL_FRAME_BYTES>> r;
    for (uint8_t u = 0; u < SERIAL_SCU_COUNT; ++u)
        for (uint8_t p : {JOINT_POSITION, JOINT_CURRENT})
            r.push_back({CMD_READJOINT, u, p, 0, 0, 0});
    for (uint8_t u : {0, 2})
        r.push_back({CMD_READSPECIAL, u, 0, 0, 0, 0});
    return r;
}

// The PC: one command at a time, the next once the reply is in.
struct Pc {
    MemoryStream stream;
    std::vector<std::array<uint8_t, SERIAL_FRAME_BYTES>> script;
    std::size_t sent = 0;

    explicit Pc() {
        for (uint8_t u = 0; u < SERIAL_SCU_COUNT; ++u)
            script.push_back({CMD_APPLYJOINT, u, APPLY_POSITION, 0, 0, 0});
    }
    void step(SerialLine &line) {
        if (stream.words.size() < sent * SERIAL_FRAME_BYTES)
            return;
        if (sent == script.size()) {
            auto reads = round_of_reads();
            script.insert(script.end(), reads.begin(), reads.end());
        }
        for (uint8_t b : script[sent])
            line.send(b);
        ++sent;
    }
};

struct Figures {
    double wall = 0;
    uint64_t cycles = 0, windows = 0, alone = 0, resumes = 0, parked = 0, frames = 0, at_once = 0, exchanges = 0;
    host_time::Seconds split;
};

uint64_t sum(Robot &robot, uint64_t (Mcu::*counter)() const) {
    uint64_t n = 0;
    for (auto &m : robot.system().mcus())
        n += (*m.*counter)();
    return n;
}

Figures counters(Robot &robot, const Pc &pc, uint64_t frames) {
    return {0,
            robot.now(),
            robot.system().windows(),
            robot.system().windows_alone(),
            sum(robot, &Mcu::fiber_resumes),
            sum(robot, &Mcu::parked_windows),
            frames,
            robot.bus().stats().frames_at_once,
            pc.sent};
}

unsigned g_threads = 1;

Figures run(bool spin_ff, bool split = false) {
    Robot robot({MASTER_FIRMWARE, SLAVE_FIRMWARE, 40e6, spin_ff, g_threads});
    Pc pc;
    SerialLine line(robot.master(), pc.stream);
    uint64_t frames = 0;
    robot.bus().on_frame([&frames](uint64_t, const can::Frame &) { ++frames; });
    uint64_t step = robot.cycles_per_ms();
    auto run_to = [&](double seconds) {
        auto end = static_cast<uint64_t>(seconds * 1000) * step;
        while (robot.now() < end) {
            robot.run_until(robot.now() + step);
            pc.step(line);
        }
    };
    run_to(kWarmupS);
    Figures before = counters(robot, pc, frames);
    host_time::enable(split);
    auto t0 = std::chrono::steady_clock::now();
    run_to(kWarmupS + kMeasuredS);
    Figures f = counters(robot, pc, frames);
    f.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    f.split = host_time::totals();
    host_time::enable(false);
    for (auto [field, from] : {std::pair{&Figures::cycles, before.cycles},
                               {&Figures::windows, before.windows},
                               {&Figures::alone, before.alone},
                               {&Figures::resumes, before.resumes},
                               {&Figures::parked, before.parked},
                               {&Figures::frames, before.frames},
                               {&Figures::at_once, before.at_once},
                               {&Figures::exchanges, before.exchanges}})
        f.*field -= from;
    return f;
}

double report(const char *label, bool spin_ff) {
    Figures best = run(spin_ff);
    for (int i = 1; i < 3; ++i) {
        Figures f = run(spin_ff);
        if (f.wall < best.wall)
            best = f;
    }
    double mcus = 1 + SERIAL_SCU_COUNT;
    std::printf("%-24s %9.2e cycles/s (9 MCUs)  real-time factor %6.2f\n", label,
                static_cast<double>(best.cycles) * mcus / best.wall, kMeasuredS / best.wall);
    std::printf("%-24s per simulated second: %.0f windows (%.0f of them on the calling thread alone), %.0f fiber "
                "switches, %.0f parked spin loops, %.0f CAN frames (%.0f at once), %.0f PC exchanges\n",
                "", best.windows / kMeasuredS, best.alone / kMeasuredS, best.resumes / kMeasuredS,
                best.parked / kMeasuredS, best.frames / kMeasuredS, best.at_once / kMeasuredS,
                best.exchanges / kMeasuredS);
    return best.wall;
}

// One more run with the host-time accounting on (kernel/host_time.h): the
// host time per MCU-second by area, from counters at the areas' borders.
void report_split(double plain_wall) {
    Figures f = run(true, true);
    double mcu_seconds = kMeasuredS * (1 + SERIAL_SCU_COUNT);
    std::printf("%-24s host time per MCU-second (the accounting slows this run by %.0f %%):\n", "",
                100 * (f.wall / plain_wall - 1));
    std::printf("%-24s", "");
    for (std::size_t a = 1; a < host_time::kAreas; ++a)
        std::printf(" %s %.3f ms,", host_time::name(static_cast<host_time::Area>(a)),
                    1e3 * f.split.by_area[a] / mcu_seconds);
    std::printf(" other %.3f ms\n", 1e3 * f.split.by_area[0] / mcu_seconds);
}

} // namespace

int main(int argc, char **argv) {
    std::string only = argc > 1 ? argv[1] : "";
    if (argc > 2)
        g_threads = static_cast<unsigned>(std::atoi(argv[2]));
    if (argc > 3 || (only != "" && only != "on" && only != "off" && only != "both") || g_threads < 1 ||
        g_threads > 64) {
        std::fprintf(stderr, "usage: pic18bench-robot [on|off|both [THREADS]]   (spin fast-forward on, off or both "
                             "(default); host threads, default 1)\n");
        return 2;
    }
    std::printf("pic18bench-robot: master + 8 units + body, a PC polling every unit; %.0f s after %.0f s\n", kMeasuredS,
                kWarmupS);
    if (only != "off")
        report_split(report("spin fast-forward on", true));
    if (only != "on")
        report("spin fast-forward off", false);
    return 0;
}
