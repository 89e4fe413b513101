#include "plant/servo.h"
#include "kernel/host_time.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace pic18 {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
constexpr double kKgcm = 9.80665e-2; // N m per kg cm

} // namespace

Servo::Servo(const ServoSpec &spec, uint64_t tcy_ps, Pin &pwm, AnalogNet &out, double initial_deg)
    : spec_(spec), tcy_s_(static_cast<double>(tcy_ps) * 1e-12), w0_(60 * kDeg / spec.sec_per_60deg),
      t_stall_(spec.stall_kgcm * kKgcm), tau_m_(spec.motor_tau_s),
      volts_per_rad_(spec.pot_volts_per_end / (kDeg * spec.travel_deg)), tau_m_cycles_(tau_m_ / tcy_s_), out_(out) {
    pwm.listen([this](uint64_t cycle, bool level) { on_edge(cycle, level); });
    seg_.x(0) = initial_deg * kDeg;
    begin(0, 0, 0, 0);
}

void Servo::on_edge(uint64_t cycle, bool level) {
    host_time::Scope plant(host_time::Area::Plant);
    if (level) {
        rise_ = cycle;
        high_ = true;
    } else if (high_) {
        high_ = false;
        on_pulse(cycle, seconds(cycle - rise_) * 1e6);
    }
}

// Width to angle, clamped to the travel; the error pulse, less than half
// the dead band either way, gives no drive; otherwise the drive lasts the
// error over (w0 * loop tau) of a frame, so that small errors decay with
// the loop's time constant and large ones slew at full speed.
void Servo::on_pulse(uint64_t cycle, double width_us) {
    if (width_us < spec_.valid_min_us || width_us > spec_.valid_max_us)
        return;
    double deg_per_us = spec_.travel_deg / spec_.us_per_end;
    commanded_deg_ = std::clamp((width_us - spec_.centre_us) * deg_per_us, -spec_.travel_deg, spec_.travel_deg);
    double error = commanded_deg_ - angle_deg(cycle);
    if (std::abs(error) <= spec_.dead_band_us / 2 * deg_per_us) {
        begin(cycle, 0, cycle, seg_.load);
        return;
    }
    double duty = std::min(1.0, std::abs(error) * kDeg / (w0_ * spec_.loop_tau_s));
    auto drive = static_cast<uint64_t>(std::llround(duty * spec_.frame_s / tcy_s_));
    begin(cycle, error > 0 ? 1 : -1, cycle + drive, seg_.load);
}

void Servo::set_load(uint64_t cycle, double newton_metres) {
    begin(cycle, seg_.u, std::max(cycle, seg_.drive_end), newton_metres);
}

// A new segment from the state at `cycle`; the line's wave holds a copy, so
// the drive in force before stays exact for the ADC's history.
void Servo::begin(uint64_t cycle, double u, uint64_t drive_end, double load) {
    if (cycle < seg_.start)
        throw std::logic_error("servo: an edge or load at cycle " + std::to_string(cycle) +
                               " comes before the state's cycle " + std::to_string(seg_.start));
    Segment s{cycle, drive_end, state(seg_, cycle), {}, u, load};
    s.x_end = evolve(s.x, u, load, seconds(drive_end - cycle));
    split_current(s);
    seg_ = s;
    out_.drive(cycle, std::make_shared<const Line>(*this, s), spec_.pot_ohms);
}

// The exact solution of w' = (w_ss - w) / tau_m with w_ss = w0 (u - Tload /
// Tstall), and theta' = w, over `seconds`.
Eigen::Vector2d Servo::evolve(const Eigen::Vector2d &x, double u, double load, double seconds) const {
    double w_ss = w0_ * (u - load / t_stall_);
    double decay = std::exp(-seconds / tau_m_);
    double excess = x(1) - w_ss;
    return {x(0) + w_ss * seconds + excess * tau_m_ * (1 - decay), w_ss + excess * decay};
}

Eigen::Vector2d Servo::state(const Segment &s, uint64_t cycle) const {
    uint64_t c = std::max(cycle, s.start);
    if (c <= s.drive_end)
        return evolve(s.x, s.u, s.load, seconds(c - s.start));
    return evolve(s.x_end, 0, s.load, seconds(c - s.drive_end));
}

// Only the supply current through the H-bridge shows; braking current
// circulates in the bridge's low side.  `x` is the state at `cycle`.
double Servo::current(const Segment &s, uint64_t cycle, const Eigen::Vector2d &x) const {
    if (cycle >= s.drive_end || s.u == 0)
        return 0;
    return spec_.stall_amps * std::abs(s.u - x(1) / w0_);
}

double Servo::volts(const Segment &s, uint64_t cycle) const {
    Eigen::Vector2d x = state(s, cycle);
    double pot = spec_.pot_volts_centre + x(0) / kDeg / spec_.travel_deg * spec_.pot_volts_per_end;
    return pot + spec_.sense_volts_per_amp * current(s, cycle, x);
}

// u - w/w0 moves monotonically from its start g0 toward its steady value
// g_ss as e^(-t/tau_m): g = g_ss + (g0 - g_ss) e^(-t/tau_m).  Where the two
// have opposite signs |u - w/w0| has a kink, at e^(-t/tau_m) = g_ss / (g_ss -
// g0); the pieces change sign at the next whole cycle (decisions V11).  The
// signs of the supply current before and from the kink; 0 while coasting.
void Servo::split_current(Segment &s) const {
    s.kink = s.start;
    if (s.u == 0)
        return;
    double g0 = s.u - s.x(1) / w0_, g_ss = s.load / t_stall_;
    auto sign = [tie = g0 + g_ss > 0 ? 1.0 : -1.0](double g) { return g > 0 ? 1.0 : g < 0 ? -1.0 : tie; };
    s.sign_to_kink = sign(g0), s.sign_from_kink = sign(g_ss);
    if (g0 * g_ss < 0) {
        double t = -tau_m_cycles_ * std::log(g_ss / (g_ss - g0));
        s.kink = std::min(s.drive_end, s.start + static_cast<uint64_t>(std::ceil(t)));
    }
}

// evolve()'s solution on the line from `origin` on: theta = theta0 + w_ss t +
// e tau_m (1 - e^(-t/tau_m)) at the pot's scale, plus, driving, the sense
// scale times Istall `sign` (u - w/w0), w = w_ss + e e^(-t/tau_m).
AnalogNet::Piece Servo::phase_piece(uint64_t origin, const Eigen::Vector2d &x, double u, double load,
                                    double sign) const {
    double w_ss = w0_ * (u - load / t_stall_);
    double excess = x(1) - w_ss;
    AnalogNet::Piece p{origin,
                       std::numeric_limits<uint64_t>::max(),
                       spec_.pot_volts_centre + volts_per_rad_ * (x(0) + excess * tau_m_),
                       volts_per_rad_ * w_ss * tcy_s_,
                       -volts_per_rad_ * excess * tau_m_,
                       tau_m_cycles_};
    if (sign != 0) {
        double volts_per_unit = sign * spec_.sense_volts_per_amp * spec_.stall_amps;
        p.a += volts_per_unit * (u - w_ss / w0_);
        p.k -= volts_per_unit * excess / w0_;
    }
    return p;
}

// The line's pieces: held before the start; driving, split at the current's
// kink; braking from drive_end.  The current stops at drive_end, a jump the
// line takes as the chord between its whole cycles drive_end - 1 and
// drive_end, as the A/D took every wave before (decisions V11).
AnalogNet::Piece Servo::piece(const Segment &s, uint64_t cycle) const {
    if (cycle < s.start)
        return {cycle, s.start, volts(s, s.start), 0, 0, tau_m_cycles_};
    if (cycle >= s.drive_end)
        return phase_piece(s.drive_end, s.x_end, 0, s.load, 0);
    bool jump = s.u != 0;
    if (jump && cycle + 1 == s.drive_end) {
        double before = volts(s, cycle);
        return {cycle, s.drive_end, before, volts(s, s.drive_end) - before, 0, tau_m_cycles_};
    }
    bool to_kink = cycle < s.kink;
    AnalogNet::Piece p = phase_piece(s.start, s.x, s.u, s.load, to_kink ? s.sign_to_kink : s.sign_from_kink);
    p.until = jump ? s.drive_end - 1 : s.drive_end;
    if (to_kink)
        p.until = std::min(p.until, s.kink);
    return p;
}

double Servo::Line::at(uint64_t cycle) const {
    return host_time::charged(host_time::Area::Plant, [&] { return servo_.volts(s_, cycle); });
}

AnalogNet::Piece Servo::Line::piece(uint64_t cycle) const {
    return host_time::charged(host_time::Area::Plant, [&] { return servo_.piece(s_, cycle); });
}

double Servo::angle_deg(uint64_t cycle) const { return state(seg_, cycle)(0) / kDeg; }
double Servo::speed_deg_s(uint64_t cycle) const { return state(seg_, cycle)(1) / kDeg; }
double Servo::current_amps(uint64_t cycle) const { return current(seg_, cycle, state(seg_, cycle)); }
double Servo::line_volts(uint64_t cycle) const { return volts(seg_, cycle); }

} // namespace pic18
