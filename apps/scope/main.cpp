// scope: run a board, record its pins and analog nets, tabulate the PWM
// channels, write the recording as a VCD and a PNG.
#include "io/vcd_stream.h"
#include "pic18sim/run_control.h"
#include "pic18sim/summary.h"
#include "protocol.h"
#include "scope/bench.h"
#include "scope/options.h"
#include "scope/output_file.h"
#include "scope/plot.h"
#include "scope/pwm_stats.h"
#include "scope/telemetry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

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

// Channel names are "servo0" on a one-unit board, "u3.servo0" on the others.
int channel_width(const Bench &b) { return b.units() == 1 ? 8 : 10; }

std::string unit_prefix(const Bench &b, int unit, const char *sep) {
    return b.units() == 1 ? "" : "u" + std::to_string(unit) + sep;
}

void print_row(int width, const std::string &channel, const char *pin, const char *kind, const Spread &s,
               double us_per_cycle) {
    std::printf("%-*s %-4s %-7s %6zu %11.3f %11.3f %11.3f %10.3f %9llu %11.1f %9llu %10llu\n", width, channel.c_str(),
                pin, kind, s.count, static_cast<double>(s.min) * us_per_cycle, s.mean * us_per_cycle,
                static_cast<double>(s.max) * us_per_cycle, static_cast<double>(s.jitter()) * us_per_cycle,
                static_cast<unsigned long long>(s.min), s.mean, static_cast<unsigned long long>(s.max),
                static_cast<unsigned long long>(s.jitter()));
}

void print_table(const Bench &b, double us_per_cycle) {
    int w = channel_width(b);
    std::printf("%-*s %-4s %-7s %6s %11s %11s %11s %10s %9s %11s %9s %10s\n", w, "channel", "pin", "kind", "count",
                "min us", "mean us", "max us", "jitter us", "min Tcy", "mean Tcy", "max Tcy", "jitter Tcy");
    for (int u = 0; u < b.units(); ++u)
        for (int i = 0; i < 3; ++i) {
            std::string channel = unit_prefix(b, u, ".") + "servo" + std::to_string(i), pin = "RC" + std::to_string(i);
            PwmStats s = b.pwm_stats(u, i);
            print_row(w, channel, pin.c_str(), "period", s.period, us_per_cycle);
            print_row(w, channel, pin.c_str(), "width", s.width, us_per_cycle);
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

// The unit's last sensor packet 0 and its servos' true angles.
void print_unit(Bench &b, int unit) {
    pic18::SlaveUnit &u = b.rig().unit(unit);
    std::string p = unit_prefix(b, unit, " ");
    if (auto s = b.rig().master().last_sensor0(u.scu_id())) {
        std::printf("%slast sensor packet 0: positions %d %d %d deg, currents %d %d %d\n", p.c_str(),
                    s->position_deg[0], s->position_deg[1], s->position_deg[2], s->current[0], s->current[1],
                    s->current[2]);
        std::printf("%s  state 0x%02X: %s\n", p.c_str(), s->state, state_words(s->state).c_str());
    } else {
        std::printf("%sno sensor packet 0 received\n", p.c_str());
    }
    for (int i = 0; i < 3; ++i)
        std::printf("%sservo%d true angle %.2f deg\n", p.c_str(), i, u.servo(i).angle_deg(b.rig().now()));
}

void print_master(Bench &b) {
    pic18::MasterStandin &m = b.rig().master();
    std::printf("master stand-in: sent %d actuation packets; received %zu sensor packets 0, %zu sensor packets 1, %d "
                "other frames\n",
                m.sent_frames(), m.sensor0().size(), m.sensor1().size(), m.unexpected_frames());
    for (int u = 0; u < b.units(); ++u)
        print_unit(b, u);
}

// Frames delivered, their share of the run's bit times, and the error
// frames the units counted (each unit counts the ones it saw).
void print_bus(Bench &b, uint64_t end) {
    can::Bus &bus = b.rig().bus();
    uint64_t errors = 0;
    for (int u = 0; u < b.units(); ++u)
        errors += b.rig().unit(u).mcu().can().stats().errors;
    double run_ns = static_cast<double>(end) * static_cast<double>(b.rig().mcu().tcy_ps()) * 1e-3;
    double load = 100.0 * static_cast<double>(b.bus_figures().bits * bus.bit_ns()) / run_ns;
    std::printf("CAN bus: %llu frames, %llu bits, bus load %.2f%%; errors seen by the units %llu\n",
                static_cast<unsigned long long>(b.bus_figures().frames),
                static_cast<unsigned long long>(b.bus_figures().bits), load, static_cast<unsigned long long>(errors));
}

// The run in a few lines for a person: the worst of every channel and unit.
struct InShort {
    Spread period, width;
    uint64_t worst_jitter = 0;
    std::size_t channels = 0;
};

InShort pwm_in_short(const Bench &b) {
    InShort r;
    r.period.min = r.width.min = UINT64_MAX;
    for (int u = 0; u < b.units(); ++u)
        for (int i = 0; i < 3; ++i) {
            PwmStats s = b.pwm_stats(u, i);
            if (!s.period.count)
                continue;
            ++r.channels;
            r.period.min = std::min(r.period.min, s.period.min);
            r.period.max = std::max(r.period.max, s.period.max);
            r.width.min = std::min(r.width.min, s.width.min);
            r.width.max = std::max(r.width.max, s.width.max);
            r.worst_jitter = std::max(r.worst_jitter, s.period.jitter());
        }
    return r;
}

void print_pwm_in_short(const Bench &b, double us_per_cycle) {
    InShort r = pwm_in_short(b);
    std::printf("in short: %zu of %d PWM channels pulsing", r.channels, 3 * b.units());
    if (r.channels)
        std::printf(": periods %llu..%llu Tcy (worst jitter %llu Tcy), widths %.1f..%.1f us",
                    static_cast<unsigned long long>(r.period.min), static_cast<unsigned long long>(r.period.max),
                    static_cast<unsigned long long>(r.worst_jitter), static_cast<double>(r.width.min) * us_per_cycle,
                    static_cast<double>(r.width.max) * us_per_cycle);
    std::printf("\n");
}

void print_units_in_short(Bench &b) {
    int answered = 0, calibrated = 0, deadline = 0, can_error = 0;
    uint64_t lost = 0, high = 0, low = 0, latency = 0;
    for (int u = 0; u < b.units(); ++u) {
        pic18::SlaveUnit &unit = b.rig().unit(u);
        if (auto s = b.rig().master().last_sensor0(unit.scu_id())) {
            ++answered;
            calibrated += (s->state & STATE_CALIBRATED) != 0;
            deadline += (s->state & STATE_DEADLINE_ERROR) != 0;
            can_error += (s->state & STATE_CAN_ERROR) != 0;
        }
        pic18::InterruptController &irq = unit.mcu().irq();
        for (std::size_t i = 0; i < pic18::kIrqCount; ++i)
            lost += irq.lost(static_cast<pic18::Irq>(i));
        high = std::max(high, irq.stats(pic18::Vector::High).max_cycles);
        low = std::max(low, irq.stats(pic18::Vector::Low).max_cycles);
        for (pic18::Vector v : {pic18::Vector::High, pic18::Vector::Low})
            latency = std::max(latency, irq.stats(v).worst_latency);
    }
    if (b.commanding())
        std::printf("  units: %d of %d answered, %d calibrated, %d with deadlineError, %d with a CAN error\n", answered,
                    b.units(), calibrated, deadline, can_error);
    std::printf("  interrupts: %llu lost; longest high ISR %llu Tcy, low ISR %llu Tcy; worst latency %llu Tcy\n",
                static_cast<unsigned long long>(lost), static_cast<unsigned long long>(high),
                static_cast<unsigned long long>(low), static_cast<unsigned long long>(latency));
}

std::string title(const ScopeOptions &o, const Bench &b) {
    std::string t = "board " + o.board + ", ";
    t += b.units() == 1 ? "SCU " + std::to_string(o.scu) : std::to_string(b.units()) + " units";
    if (o.from > 0 || o.to < o.seconds)
        return t + ", " + format_seconds(o.from) + " s to " + format_seconds(o.to) + " s";
    return t + ", " + format_seconds(o.seconds) + " s";
}

uint64_t to_cycles(double seconds, uint64_t tcy_ps) {
    return static_cast<uint64_t>(std::round(seconds * 1e12 / static_cast<double>(tcy_ps)));
}

// The PNG shows the window [from, to] of the run (the VCD was written as it went).
void write_outputs(Bench &b, const ScopeOptions &o, std::ofstream *vcd, OutputFile *png, Window w) {
    if (png)
        png->write_and_close(encode_png(render_plot(b.lanes(), w, b.rig().mcu().tcy_ps(), title(o, b))));
    if (vcd && !vcd->flush())
        throw pic18::SimError("writing an output file failed");
}

void print_header(const ScopeOptions &o, Bench &b, uint64_t end, Window w) {
    uint64_t tcy_ps = b.rig().mcu().tcy_ps();
    if (b.units() == 1)
        std::printf("scope: board %s, SCU %d, firmware %s\n", o.board.c_str(), o.scu, o.firmware.c_str());
    else
        std::printf("scope: board %s, %d units (SCU 0..%d), firmware %s\n", o.board.c_str(), b.units(), b.units() - 1,
                    o.firmware.c_str());
    if (b.commanding())
        std::printf("master: the C++ stand-in (boards/master_standin), not the master firmware\n");
    std::printf("simulated %llu Tcy = %.6f s at %g MHz\n", static_cast<unsigned long long>(end),
                static_cast<double>(end) * static_cast<double>(tcy_ps) * 1e-12, b.rig().config().fosc_hz / 1e6);
    if (w.begin > 0 || w.end < end)
        std::printf("window %llu..%llu Tcy (%s s to %s s) for the VCD and the PNG; the table covers the whole run\n",
                    static_cast<unsigned long long>(w.begin), static_cast<unsigned long long>(w.end),
                    format_seconds(o.from).c_str(), format_seconds(o.to).c_str());
}

// --pace: the run waits until `wall_s` wall seconds from `start` have passed.
void hold_pace(std::chrono::steady_clock::time_point start, double wall_s) {
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(wall_s)));
}

// --lcm: the link and what it publishes; its commands act on the bench.
struct Lcm {
    telemetry::Link link;
    ScopeTelemetry telemetry;
    Lcm(const std::string &url, Bench &b) : link(url, ScopeTelemetry::kPrefix), telemetry(b, link) {}

    // At a period's end: what it closed goes out, then the commands act.
    void at_period(uint64_t cycle) {
        telemetry.publish(cycle, false);
        link.serve(telemetry.boundary(cycle), telemetry, [] { return false; });
    }
    // The run's last messages; the link's figures go to stderr so that
    // stdout is the same with and without --lcm.
    void finish(uint64_t end) {
        telemetry.publish(end, true);
        link.flush();
        telemetry::LinkStats s = link.stats();
        std::cerr << "scope: lcm: " << s.published << " messages published, " << s.dropped << " dropped, " << s.commands
                  << " commands" << std::endl;
    }
};

int run(const ScopeOptions &o) {
    auto vcd = open_output(o.vcd_path);
    std::optional<OutputFile> png;
    if (!o.png_path.empty())
        png.emplace(o.png_path);
    auto wall = std::chrono::steady_clock::now();
    Bench b(o);
    uint64_t tcy_ps = b.rig().mcu().tcy_ps();
    uint64_t end = std::max<uint64_t>(1, to_cycles(o.seconds, tcy_ps));
    uint64_t begin = std::min(end - 1, to_cycles(o.from, tcy_ps));
    Window w{begin, std::clamp(to_cycles(o.to, tcy_ps), begin + 1, end)};
    std::optional<pic18::VcdStream> stream;
    if (vcd)
        stream.emplace(*vcd, tcy_ps, b.digital(), b.analog(), w.begin, w.end);
    std::unique_ptr<Lcm> lcm = o.lcm_url.empty() ? nullptr : std::make_unique<Lcm>(o.lcm_url, b);
    std::function<void(uint64_t)> at_period;
    auto start = std::chrono::steady_clock::now();
    if (lcm || o.pace > 0)
        at_period = [&lcm, &o, start, tcy_ps](uint64_t cycle) {
            if (lcm)
                lcm->at_period(cycle);
            if (o.pace > 0)
                hold_pace(start, static_cast<double>(cycle) * static_cast<double>(tcy_ps) * 1e-12 / o.pace);
        };
    end = std::max<uint64_t>(1, b.run(end, w, stream ? &*stream : nullptr, at_period));
    if (lcm)
        lcm->finish(end);
    double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    print_header(o, b, end, w);
    print_table(b, static_cast<double>(tcy_ps) * 1e-6);
    if (b.commanding())
        print_master(b);
    print_bus(b, end);
    std::fflush(stdout);
    for (int u = 0; u < b.units(); ++u)
        pic18::print_mcu_summary(std::cout, b.rig().unit(u).mcu(), end);
    std::cout.flush();
    write_outputs(b, o, vcd.get(), png ? &*png : nullptr, w);
    print_pwm_in_short(b, static_cast<double>(tcy_ps) * 1e-6);
    print_units_in_short(b);
    std::printf("wall time %.3f s, real-time factor %.2f\n", wall_s, o.seconds / wall_s);
    return pic18::report_faults("scope", b.rig().system()) ? 1 : 0;
}

} // namespace

int main(int argc, char **argv) {
    return pic18::cli::guarded("scope", [&] {
        ScopeOptions o = parse_options(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help) {
            std::fputs(usage_text(), stdout);
            return 0;
        }
        if (o.firmware.empty())
            o.firmware = SCOPE_SLAVE_FIRMWARE;
        return run(o);
    });
}
