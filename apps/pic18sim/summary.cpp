#include "pic18sim/summary.h"

#include <cstdio>
#include <string>

namespace pic18 {

namespace {

std::string fmt(const char *f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

std::string hex3(uint16_t a) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%03X", a);
    return buf;
}

double sim_seconds(System &sys, const RunFigures &run) {
    return static_cast<double>(run.cycles) * static_cast<double>(sys.mcus().front()->tcy_ps()) * 1e-12;
}

double mean(const IsrStats &s) { return s.count ? static_cast<double>(s.total_cycles) / s.count : 0.0; }

// JSON strings here are file paths and fixed names: escape what JSON requires.
std::string quoted(const std::string &s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            out += '\\', out += c;
        else if (static_cast<unsigned char>(c) < 0x20)
            out += fmt("\\u%04x", static_cast<unsigned char>(c));
        else
            out += c;
    }
    return out + "\"";
}

void text_isrs(std::ostream &out, Mcu &m) {
    out << "  ISR    count      min Tcy  max Tcy  mean Tcy  worst latency Tcy\n";
    for (Vector v : {Vector::High, Vector::Low}) {
        const IsrStats &s = m.irq().stats(v);
        char line[160];
        if (s.count)
            std::snprintf(line, sizeof line, "  %-5s  %-9llu  %-7llu  %-7llu  %-8.1f  %llu\n",
                          v == Vector::High ? "high" : "low", (unsigned long long)s.count,
                          (unsigned long long)s.min_cycles, (unsigned long long)s.max_cycles, mean(s),
                          (unsigned long long)s.worst_latency);
        else
            std::snprintf(line, sizeof line, "  %-5s  0\n", v == Vector::High ? "high" : "low");
        out << line;
    }
}

void text_lost(std::ostream &out, Mcu &m) {
    std::string lost;
    for (std::size_t i = 0; i < kIrqCount; ++i)
        if (uint64_t n = m.irq().lost(static_cast<Irq>(i)))
            lost += std::string(" ") + InterruptController::name(static_cast<Irq>(i)) + " " + std::to_string(n);
    out << "  lost interrupts:" << (lost.empty() ? " none" : lost) << "\n";
}

void text_usart(std::ostream &out, Mcu &m) {
    const UsartStats &u = m.usart().stats();
    if (u.sent || u.received || u.framing_errors || u.overruns)
        out << "  USART: sent " << u.sent << ", received " << u.received << ", framing errors " << u.framing_errors
            << ", overruns " << u.overruns << "\n";
}

// A TAD under 1.6 us still converts here, but the part's result would be unreliable.
void text_adc(std::ostream &out, Mcu &m) {
    const Adc &a = m.adc();
    if (!a.conversions())
        return;
    out << "  A/D: " << a.conversions() << " conversions";
    if (a.tad_too_short())
        out << "; warning: " << a.tad_too_short() << " with TAD below 1.6 us (unreliable on the part)";
    out << "\n";
}

std::string json_adc(Mcu &m) {
    return ",\"adc\":{\"conversions\":" + std::to_string(m.adc().conversions()) +
           ",\"tad_too_short\":" + std::to_string(m.adc().tad_too_short()) + "}";
}

void text_can(std::ostream &out, Mcu &m) {
    if (!m.can().attached())
        return;
    const CanStats &c = m.can().stats();
    can::Counters k = m.can().counters();
    out << "  CAN: TEC " << k.tec << ", REC " << k.rec << ", " << can::name(k.state) << "; sent " << c.sent
        << ", received " << c.received << ", errors " << c.errors << ", lost arbitration " << c.lost_arbitration
        << ", overflows " << c.overflows << "\n";
}

std::string json_can(Mcu &m) {
    if (!m.can().attached())
        return ",\"can\":null";
    const CanStats &c = m.can().stats();
    can::Counters k = m.can().counters();
    return ",\"can\":{\"tec\":" + std::to_string(k.tec) + ",\"rec\":" + std::to_string(k.rec) +
           ",\"state\":" + quoted(can::name(k.state)) + ",\"sent\":" + std::to_string(c.sent) +
           ",\"received\":" + std::to_string(c.received) + ",\"errors\":" + std::to_string(c.errors) +
           ",\"lost_arbitration\":" + std::to_string(c.lost_arbitration) +
           ",\"overflows\":" + std::to_string(c.overflows) + "}";
}

void text_bus(std::ostream &out, System &sys, const CanFigures &f) {
    const can::Bus::Stats &s = sys.can_bus()->stats();
    out << "CAN bus " << fmt("%.0f", 1e9 / static_cast<double>(f.bit_ns)) << " bit/s: " << f.frames
        << " frames delivered (" << s.frames_at_once << " computed at once, " << s.samples
        << " bit samples taken bit by bit)" << (f.log.empty() ? "" : "; log " + f.log) << "\n";
}

std::string json_bus(System &sys, const std::optional<CanFigures> &f) {
    if (!f)
        return ",\"can_bus\":null";
    const can::Bus::Stats &s = sys.can_bus()->stats();
    return ",\"can_bus\":{\"bitrate\":" + fmt("%.0f", 1e9 / static_cast<double>(f->bit_ns)) +
           ",\"frames\":" + std::to_string(f->frames) + ",\"frames_at_once\":" + std::to_string(s.frames_at_once) +
           ",\"bit_samples\":" + std::to_string(s.samples) +
           ",\"log\":" + (f->log.empty() ? std::string("null") : quoted(f->log)) + "}";
}

void text_far_end(std::ostream &out, const FarEndFigures &f) {
    out << "USART pty " << f.pty << " ("
        << (f.baud > 0 ? fmt("%.0f Bd", f.baud) : std::string("at the firmware's rate")) << "): host sent "
        << f.line.sent << ", host received " << f.line.received << " (framing errors " << f.line.framing_errors
        << ", not taken by the host " << f.dropped << ")\n";
    if (f.line.dropped || f.line.unheard)
        out << "usart: " << f.line.dropped << " bytes from the host dropped (queue full), " << f.line.unheard
            << " never read (receiver off)\n";
}

std::string json_usart(Mcu &m) {
    const UsartStats &u = m.usart().stats();
    return ",\"usart\":{\"sent\":" + std::to_string(u.sent) + ",\"received\":" + std::to_string(u.received) +
           ",\"framing_errors\":" + std::to_string(u.framing_errors) + ",\"overruns\":" + std::to_string(u.overruns) +
           "}";
}

std::string json_far_end(const std::optional<FarEndFigures> &f) {
    if (!f)
        return ",\"usart_pty\":null";
    return ",\"usart_pty\":{\"path\":" + quoted(f->pty) + ",\"baud\":" +
           (f->baud > 0 ? fmt("%.0f", f->baud) : std::string("null")) + ",\"host_sent\":" +
           std::to_string(f->line.sent) + ",\"host_received\":" + std::to_string(f->line.received) +
           ",\"host_framing_errors\":" + std::to_string(f->line.framing_errors) +
           ",\"host_dropped\":" + std::to_string(f->line.dropped) +
           ",\"host_unread\":" + std::to_string(f->line.unheard) + ",\"dropped\":" + std::to_string(f->dropped) + "}";
}

} // namespace

void print_mcu_summary(std::ostream &out, Mcu &m, uint64_t cycles) {
    out << m.name() << "  firmware " << m.firmware()->image().path() << " (cost profile "
        << m.firmware()->info().profile << ")\n";
    text_isrs(out, m);
    text_lost(out, m);
    text_usart(out, m);
    text_adc(out, m);
    text_can(out, m);
    out << "  spin fast-forward skipped " << m.spin_skipped_cycles() << " cycles ("
        << fmt("%.1f", 100.0 * static_cast<double>(m.spin_skipped_cycles()) / static_cast<double>(cycles))
        << "% of the run)\n";
    if (m.main_returned())
        out << "  main() returned at cycle " << m.main_returned_at() << "; the MCU idled from there\n";
    for (const auto &[addr, n] : m.bus().unimplemented_accesses())
        out << "  warning: " << n << " access(es) to SFR " << hex3(addr) << ", which no model implements\n";
}

void print_text_summary(std::ostream &out, System &sys, const RunFigures &run) {
    auto &mcus = sys.mcus();
    double sim_s = sim_seconds(sys, run);
    double total_cycles = static_cast<double>(run.cycles) * static_cast<double>(mcus.size());
    out << "pic18sim: " << mcus.size() << " MCU" << (mcus.size() > 1 ? "s" : "") << " at "
        << fmt("%g", mcus.front()->config().fosc_hz / 1e6) << " MHz (Tcy "
        << fmt("%g", static_cast<double>(mcus.front()->tcy_ps()) / 1000.0) << " ns)\n";
    out << "simulated " << run.cycles << " cycles = " << fmt("%.6f", sim_s) << " s per MCU\n";
    out << "wall time " << fmt("%.3f", run.wall_seconds) << " s: "
        << fmt("%.1f", total_cycles / run.wall_seconds / 1e6) << " M simulated cycles/s, real-time factor "
        << fmt("%.2f", sim_s / run.wall_seconds) << "\n";
    if (run.stopped_by_signal)
        out << "stopped by a signal after " << run.cycles << " cycles\n";
    if (run.far_end)
        text_far_end(out, *run.far_end);
    if (run.can)
        text_bus(out, sys, *run.can);
    for (auto &m : mcus)
        print_mcu_summary(out, *m, run.cycles);
}

void print_json_summary(std::ostream &out, System &sys, const RunFigures &run) {
    auto &mcus = sys.mcus();
    double sim_s = sim_seconds(sys, run);
    out << "{\"fosc_hz\":" << fmt("%.0f", mcus.front()->config().fosc_hz) << ",\"cycles\":" << run.cycles
        << ",\"simulated_seconds\":" << fmt("%.9f", sim_s) << ",\"wall_seconds\":" << fmt("%.6f", run.wall_seconds)
        << ",\"cycles_per_second\":"
        << fmt("%.0f", static_cast<double>(run.cycles) * mcus.size() / run.wall_seconds)
        << ",\"real_time_factor\":" << fmt("%.4f", sim_s / run.wall_seconds)
        << ",\"stopped_by_signal\":" << (run.stopped_by_signal ? "true" : "false") << json_far_end(run.far_end)
        << json_bus(sys, run.can) << ",\"mcus\":[";
    for (std::size_t i = 0; i < mcus.size(); ++i) {
        Mcu &m = *mcus[i];
        out << (i ? "," : "") << "{\"name\":" << quoted(m.name()) << ",\"firmware\":"
            << quoted(m.firmware()->image().path()) << ",\"profile\":" << quoted(m.firmware()->info().profile)
            << ",\"isr\":{";
        for (Vector v : {Vector::High, Vector::Low}) {
            const IsrStats &s = m.irq().stats(v);
            out << (v == Vector::Low ? "," : "") << (v == Vector::High ? "\"high\"" : "\"low\"")
                << ":{\"count\":" << s.count << ",\"min_cycles\":" << (s.count ? s.min_cycles : 0)
                << ",\"max_cycles\":" << s.max_cycles << ",\"mean_cycles\":" << fmt("%.3f", mean(s))
                << ",\"worst_latency_cycles\":" << s.worst_latency << "}";
        }
        out << "},\"lost_interrupts\":{";
        bool first = true;
        for (std::size_t k = 0; k < kIrqCount; ++k)
            if (uint64_t n = m.irq().lost(static_cast<Irq>(k))) {
                out << (first ? "" : ",") << quoted(InterruptController::name(static_cast<Irq>(k))) << ":" << n;
                first = false;
            }
        out << "}" << json_usart(m) << json_adc(m) << json_can(m) << ",\"spin_skipped_cycles\":" << m.spin_skipped_cycles() << ",\"main_returned_at\":"
            << (m.main_returned() ? std::to_string(m.main_returned_at()) : "null") << ",\"unimplemented_sfr\":{";
        first = true;
        for (const auto &[addr, n] : m.bus().unimplemented_accesses()) {
            out << (first ? "" : ",") << quoted(hex3(addr)) << ":" << n;
            first = false;
        }
        out << "}}";
    }
    out << "]}\n";
}

} // namespace pic18
