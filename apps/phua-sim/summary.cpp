#include "phua-sim/summary.h"

#include "pic18sim/summary.h"
#include "protocol.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

namespace phua {

namespace {

using Json = nlohmann::ordered_json;

double seconds(pic18::Robot &robot, uint64_t cycles) {
    return static_cast<double>(cycles) * static_cast<double>(robot.master().tcy_ps()) * 1e-12;
}

// A figure to `digits` decimals, as printf's "%.<digits>f" gives it.
double decimals(double v, int digits) { return std::stod(fmt::format("{:.{}f}", v, digits)); }

std::string state_words(const std::optional<uint8_t> &state) {
    if (!state)
        return "no sensor packet 0 seen";
    std::string w = fmt::format("state 0x{:02X}", *state);
    w += (*state & STATE_CALIBRATED) ? ", calibrated" : ", not calibrated";
    w += (*state & STATE_PWM) ? ", PWM on" : ", PWM off";
    if (*state & STATE_DEADLINE_ERROR)
        w += ", DEADLINE ERROR";
    if (*state & STATE_CAN_ERROR)
        w += ", CAN ERROR";
    return w;
}

std::string spread_words(const scope::Spread &s) {
    return fmt::format("{} x {}..{} Tcy (mean {:.1f})", s.count, s.min, s.max, s.mean);
}

void text_unit(std::ostream &out, pic18::Robot &robot, const Monitor &mon, int u) {
    UnitReport r = mon.unit(u);
    can::Counters k = robot.unit(u).mcu().can().counters();
    fmt::print(out, "scu{}: {} sensor packets 0, last {}; CAN {} (TEC {}, REC {})\n", u, r.sensor0,
               state_words(r.last_state), can::name(k.state), k.tec, k.rec);
    for (std::size_t i = 0; i < 3; ++i)
        fmt::print(out, "  servo{} RC{}: period {}; width {}\n", i, i, spread_words(r.pwm[i].period),
                   spread_words(r.pwm[i].width));
}

Json json_spread(const scope::Spread &s) {
    return {{"count", s.count}, {"min_cycles", s.min}, {"max_cycles", s.max}, {"mean_cycles", decimals(s.mean, 3)}};
}

Json json_can(pic18::Mcu &m) {
    const pic18::CanStats &c = m.can().stats();
    can::Counters k = m.can().counters();
    return {{"state", can::name(k.state)},
            {"tec", k.tec},
            {"rec", k.rec},
            {"sent", c.sent},
            {"received", c.received},
            {"errors", c.errors},
            {"lost_arbitration", c.lost_arbitration},
            {"overflows", c.overflows}};
}

Json json_unit(pic18::Robot &robot, const Monitor &mon, int u) {
    UnitReport r = mon.unit(u);
    Json servos = Json::array();
    for (const scope::PwmStats &s : r.pwm)
        servos.push_back({{"period", json_spread(s.period)}, {"width", json_spread(s.width)}});
    Json state = r.last_state ? Json(*r.last_state) : Json(nullptr);
    return {{"scu", u},
            {"sensor0_packets", r.sensor0},
            {"last_state", state},
            {"calibrated", r.last_state && (*r.last_state & STATE_CALIBRATED)},
            {"deadline_error", r.last_state && (*r.last_state & STATE_DEADLINE_ERROR)},
            {"can", json_can(robot.unit(u).mcu())},
            {"servos", servos}};
}

Json json_isr(const pic18::IsrStats &s) {
    return {{"count", s.count}, {"max_cycles", s.max_cycles}, {"worst_latency_cycles", s.worst_latency}};
}

Json json_mcu(pic18::Mcu &m) {
    Json lost = Json::object();
    for (std::size_t k = 0; k < pic18::kIrqCount; ++k)
        if (uint64_t n = m.irq().lost(static_cast<pic18::Irq>(k)))
            lost[pic18::InterruptController::name(static_cast<pic18::Irq>(k))] = n;
    const pic18::FirmwareFault *f = m.fault();
    return {{"name", m.name()},
            {"isr",
             {{"high", json_isr(m.irq().stats(pic18::Vector::High))},
              {"low", json_isr(m.irq().stats(pic18::Vector::Low))}}},
            {"lost_interrupts", lost},
            {"fault", f ? Json{{"cycle", f->cycle}, {"what", f->what_happened}} : Json(nullptr)}};
}

Json json_master(pic18::Mcu &m, const PtyFigures &p) {
    const pic18::UsartStats &u = m.usart().stats();
    return {
        {"usart",
         {{"sent", u.sent}, {"received", u.received}, {"framing_errors", u.framing_errors}, {"overruns", u.overruns}}},
        {"pty",
         {{"path", p.path},
          {"host_sent", p.line.sent},
          {"host_received", p.line.received},
          {"host_framing_errors", p.line.framing_errors},
          {"host_dropped", p.line.dropped},
          {"dropped", p.dropped}}},
        {"can", json_can(m)}};
}

} // namespace

void print_text_summary(std::ostream &out, pic18::Robot &robot, const Monitor &mon, const RunReport &run) {
    double sim_s = seconds(robot, run.cycles);
    fmt::print(out, "phua-sim: master and {} slave units at {:g} MHz; simulated {} cycles = {:.6f} s\n", robot.units(),
               robot.master().config().fosc_hz / 1e6, run.cycles, sim_s);
    fmt::print(out, "wall time {:.3f} s, real-time factor {:.2f}\n", run.wall_seconds, sim_s / run.wall_seconds);
    if (run.stopped_by_signal)
        fmt::print(out, "stopped by a signal after {} cycles\n", run.cycles);
    fmt::print(out, "pty {}: host sent {}, host received {} (framing errors {}, not taken by the host {})\n",
               run.pty.path, run.pty.line.sent, run.pty.line.received, run.pty.line.framing_errors, run.pty.dropped);
    fmt::print(out, "CAN bus 1 Mbit/s: {} frames delivered{}\n", mon.frames(),
               run.can_log.empty() ? "" : "; log " + run.can_log);
    for (int u = 0; u < robot.units(); ++u)
        text_unit(out, robot, mon, u);
    for (auto &m : robot.system().mcus())
        pic18::print_mcu_summary(out, *m, std::max<uint64_t>(run.cycles, 1));
}

void print_json_summary(std::ostream &out, pic18::Robot &robot, const Monitor &mon, const RunReport &run) {
    double sim_s = seconds(robot, run.cycles);
    Json j = {{"fosc_hz", static_cast<int64_t>(robot.master().config().fosc_hz)},
              {"cycles", run.cycles},
              {"simulated_seconds", decimals(sim_s, 9)},
              {"wall_seconds", decimals(run.wall_seconds, 6)},
              {"real_time_factor", decimals(sim_s / run.wall_seconds, 4)},
              {"stopped_by_signal", run.stopped_by_signal},
              {"can_bus",
               {{"bitrate", static_cast<int64_t>(1'000'000'000 / robot.bus().bit_ns())},
                {"frames", mon.frames()},
                {"log", run.can_log.empty() ? Json(nullptr) : Json(run.can_log)}}},
              {"master", json_master(robot.master(), run.pty)},
              {"units", Json::array()},
              {"mcus", Json::array()}};
    for (int u = 0; u < robot.units(); ++u)
        j["units"].push_back(json_unit(robot, mon, u));
    for (auto &m : robot.system().mcus())
        j["mcus"].push_back(json_mcu(*m));
    out << j.dump(-1, ' ', false, Json::error_handler_t::replace) << "\n";
}

} // namespace phua
