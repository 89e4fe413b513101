// scope: run a board, record its pins and analog nets, tabulate the PWM
// channels, write the recording as a VCD and a PNG.
#include "bench.h"
#include "options.h"
#include "plot.h"
#include "pwm_stats.h"
#include "protocol.h"
#include "summary.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

using namespace scope;

namespace {

// Opened before the run, so an unwritable path fails at once.
std::unique_ptr<std::ofstream> open_output(const std::string &path) {
    if (path.empty())
        return nullptr;
    auto f = std::make_unique<std::ofstream>(path, std::ios::binary);
    if (!*f)
        throw UsageError("cannot write " + path);
    return f;
}

void print_row(const char *channel, const char *pin, const char *kind, const Spread &s, double us_per_cycle) {
    std::printf("%-8s %-4s %-7s %6zu %11.3f %11.3f %11.3f %10.3f %9llu %11.1f %9llu %10llu\n", channel, pin, kind,
                s.count, static_cast<double>(s.min) * us_per_cycle, s.mean * us_per_cycle,
                static_cast<double>(s.max) * us_per_cycle, static_cast<double>(s.jitter()) * us_per_cycle,
                static_cast<unsigned long long>(s.min), s.mean, static_cast<unsigned long long>(s.max),
                static_cast<unsigned long long>(s.jitter()));
}

void print_table(const Bench &b, double us_per_cycle) {
    std::printf("%-8s %-4s %-7s %6s %11s %11s %11s %10s %9s %11s %9s %10s\n", "channel", "pin", "kind", "count",
                "min us", "mean us", "max us", "jitter us", "min Tcy", "mean Tcy", "max Tcy", "jitter Tcy");
    for (int i = 0; i < 3; ++i) {
        std::string channel = "servo" + std::to_string(i), pin = "RC" + std::to_string(i);
        PwmStats s = pwm_stats(b.pwm(i).initial(), b.pwm(i).edges());
        print_row(channel.c_str(), pin.c_str(), "period", s.period, us_per_cycle);
        print_row(channel.c_str(), pin.c_str(), "width", s.width, us_per_cycle);
    }
}

// The state byte of sensor packet 0 in words (protocol.h).
std::string state_words(uint8_t state) {
    std::string w;
    auto add = [&](bool on, const std::string &what) {
        if (on)
            w += (w.empty() ? "" : ", ") + what;
    };
    add(state & STATE_PWM, "PWM on");
    add(state & STATE_FILTER, "filter on");
    add(state & STATE_CALIBRATED, "calibrated");
    for (int i = 0; i < 3; ++i)
        add(state & STATE_MOTION_FIN(i), "servo" + std::to_string(i) + " motion finished");
    add(state & STATE_DEADLINE_ERROR, "DEADLINE ERROR");
    add(state & STATE_CAN_ERROR, "CAN ERROR");
    return w.empty() ? "nothing set" : w;
}

void print_master(Bench &b, int scu) {
    pic18::MasterStandin &m = b.rig().master();
    std::printf("master stand-in: sent %d actuation packets; received %zu sensor packets 0, %zu sensor packets 1, %d "
                "other frames\n",
                m.sent_frames(), m.sensor0().size(), m.sensor1().size(), m.unexpected_frames());
    if (auto s = m.last_sensor0(scu)) {
        std::printf("last sensor packet 0: positions %d %d %d deg, currents %d %d %d\n", s->position_deg[0],
                    s->position_deg[1], s->position_deg[2], s->current[0], s->current[1], s->current[2]);
        std::printf("  state 0x%02X: %s\n", s->state, state_words(s->state).c_str());
    }
    for (int i = 0; i < 3; ++i)
        std::printf("servo%d true angle %.2f deg\n", i, b.rig().servo(i).angle_deg(b.rig().now()));
}

std::string title(const ScopeOptions &o, double seconds) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "board %s, SCU %d, %g s", o.board.c_str(), o.scu, seconds);
    return buf;
}

void write_outputs(Bench &b, const ScopeOptions &o, std::ofstream *vcd, std::ofstream *png, uint64_t end) {
    uint64_t tcy_ps = b.rig().mcu().tcy_ps();
    if (vcd)
        pic18::write_vcd(*vcd, tcy_ps, b.digital(), b.analog(), end);
    if (png) {
        Bytes bytes = encode_png(render_plot(b.traces(), end, tcy_ps, title(o, o.seconds)));
        png->write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
    for (std::ofstream *f : {vcd, png})
        if (f && !f->flush())
            throw pic18::SimError("writing an output file failed");
}

int run(const ScopeOptions &o) {
    auto vcd = open_output(o.vcd_path);
    auto png = open_output(o.png_path);
    auto wall = std::chrono::steady_clock::now();
    Bench b(o);
    uint64_t tcy_ps = b.rig().mcu().tcy_ps();
    auto end = static_cast<uint64_t>(std::max(1.0, std::round(o.seconds * 1e12 / static_cast<double>(tcy_ps))));
    b.run(end);
    double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    std::printf("scope: board %s, SCU %d, firmware %s\n", o.board.c_str(), o.scu, o.firmware.c_str());
    std::printf("simulated %llu Tcy = %.6f s at %g MHz\n", static_cast<unsigned long long>(end),
                static_cast<double>(end) * static_cast<double>(tcy_ps) * 1e-12, b.rig().config().fosc_hz / 1e6);
    print_table(b, static_cast<double>(tcy_ps) * 1e-6);
    if (b.commanding())
        print_master(b, o.scu);
    std::fflush(stdout);
    pic18::print_mcu_summary(std::cout, b.rig().mcu(), end);
    std::cout.flush();
    write_outputs(b, o, vcd.get(), png.get(), end);
    std::printf("wall time %.3f s, real-time factor %.2f\n", wall_s, o.seconds / wall_s);
    return 0;
}

} // namespace

int main(int argc, char **argv) {
    try {
        ScopeOptions o = parse_options(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help) {
            std::fputs(usage_text(), stdout);
            return 0;
        }
        if (o.firmware.empty())
            o.firmware = SCOPE_SLAVE_FIRMWARE;
        return run(o);
    } catch (const UsageError &e) {
        std::cerr << "scope: " << e.what() << std::endl;
        return 2;
    } catch (const std::exception &e) {
        std::cerr << "scope: " << e.what() << std::endl;
        return 1;
    }
}
