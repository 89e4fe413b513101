#include "periph/adc.h"

#include "pic18/sfr_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pic18 {

namespace b = pic18::bits;

namespace {

const AnalogNet::Drive kNothing{}; // CHS 5..7: no input on the F258

// ANn -> the PORTA bit of its pin: AN0..AN3 = RA0..RA3, AN4 = RA5.
uint8_t porta_bits(uint8_t analog) { return static_cast<uint8_t>((analog & 0x0F) | ((analog & 0x10) << 1)); }

} // namespace

// PCFG3:0, fact sheet 5.3 (docs/decisions.md A7); the F258 has AN0..AN4.
const std::array<Adc::Pcfg, 16> Adc::kPcfg = {{
    {0x1F, false, false},
    {0x1F, true, false},
    {0x1F, false, false},
    {0x1F, true, false},
    {0x0B, false, false},
    {0x0B, true, false},
    {0x00, false, false},
    {0x00, false, false},
    {0x1F, true, true},
    {0x1F, false, false},
    {0x1F, true, false},
    {0x1F, true, true},
    {0x1F, true, true},
    {0x0F, true, true},
    {0x01, false, false},
    {0x0D, true, true},
}};

Adc::Adc(Core &core, SfrBus &bus, InterruptController &irq, Port &porta, uint64_t tcy_ps)
    : core_(core), bus_(bus), irq_(irq), porta_(porta), tcy_ps_(tcy_ps), done_(this, &Adc::on_done) {
    // ADCON0 bit 1 and ADCON1 bits 5:4 are unimplemented; ADRES is unknown
    // after power-on and reads 0 here.
    bus_.define(this, {
                          {.addr = sfr::ADCON0,
                           .reset = 0x00,
                           .bits = rw(0xFD),
                           .write = wr<&Adc::write_adcon0>,
                           .pre_write = pre<&Adc::before_adcon0>},
                          {sfr::ADCON1, 0x00, rw(0xCF), nullptr, wr<&Adc::write_adcon1>},
                          {sfr::ADRESL, 0x00, rw(0xFF)},
                          {sfr::ADRESH, 0x00, rw(0xFF)},
                      });
    for (int ch = 0; ch < kChannels; ++ch)
        an(ch).listen([this, ch](uint64_t cycle) { on_net(ch, cycle); });
    porta_.set_analog_mask(porta_bits(pcfg().analog));
}

const Adc::Pcfg &Adc::pcfg() const { return kPcfg[bus_.get(sfr::ADCON1) & 0x0F]; }

int Adc::selected() const {
    int chs = (bus_.get(sfr::ADCON0) >> b::ADCON0::CHS) & 0x07;
    return chs < kChannels ? chs : -1;
}

const AnalogNet::Drive &Adc::input() const {
    int ch = selected();
    return ch < 0 ? kNothing : nets_[static_cast<std::size_t>(ch)].current();
}

// The sampling switch is closed while the converter is on and idle.
bool Adc::tracking() const { return bus_.bit(sfr::ADCON0, b::ADCON0::ADON) && !converting(); }

// TAD: 2, 4, 8, 16, 32 or 64 Tosc (ADCS2:ADCS0 = 000, 100, 001, 101, 010,
// 110), or 0 for the internal RC oscillator (x11).
unsigned Adc::tad_tosc() const {
    unsigned adcs = (bus_.get(sfr::ADCON0) >> b::ADCON0::ADCS) & 0x03;
    if (adcs == 3)
        return 0;
    return (2u << (2 * adcs)) << (bus_.bit(sfr::ADCON1, b::ADCON1::ADCS2) ? 1 : 0);
}

uint64_t Adc::tad_ps() const {
    unsigned tosc = tad_tosc();
    return tosc ? tosc * tcy_ps_ / 4 : kRcTadPs;
}

// The GO write's Q4 starts the conversion, 12 TAD long; the Q4 that ends it
// loads the result, and the instruction after it is the first to see it
// (decisions A1).  With a TAD of k Tosc the 12 TAD are exactly 3k Tcy.  The
// RC oscillator starts 1 Tcy after GO and runs independently of Tcy: the
// load waits for the next Q4.
uint64_t Adc::conversion_cycles() const {
    if (unsigned tosc = tad_tosc())
        return kTadPerConversion * tosc / 4 + 1;
    return 1 + (tcy_ps_ + kTadPerConversion * kRcTadPs + tcy_ps_ - 1) / tcy_ps_;
}

double Adc::hold_voltage() {
    settle(core_.now(), input());
    return v_hold_;
}

// Bring CHOLD from settled_at_ to `to` under `drive`, the input in force
// over that interval.  A constant input is exact; an open input (or a
// disconnected capacitor) keeps the charge.
void Adc::settle(uint64_t to, const AnalogNet::Drive &drive) {
    if (to <= settled_at_)
        return;
    if (tracking() && !drive.open()) {
        double tau = kCHold * (kRic + kRss + drive.ohms) / (static_cast<double>(tcy_ps_) * 1e-12);
        if (drive.has_pieces())
            settle_pieces(settled_at_, to, drive, tau);
        else if (drive.wave)
            settle_continuous(settled_at_, to, drive, tau);
        else
            v_hold_ = drive.volts + (v_hold_ - drive.volts) * std::exp(-static_cast<double>(to - settled_at_) / tau);
    }
    settled_at_ = to;
}

// CHOLD behind tau follows a ramp input a + b t exactly:
// v(T) = a + b (T - tau) + (v0 - a + b tau) e^(-T/tau), `decay` = e^(-T/tau).
static double follow_ramp(double v0, double a, double b, double cycles, double tau, double decay) {
    return a + b * (cycles - tau) + (v0 - a + b * tau) * decay;
}

double Adc::sample(const AnalogNet::Drive &drive, uint64_t cycle) {
    ++wave_evaluations_;
    return drive.wave->at(cycle);
}

// Whether the input lies within kRampTolerance of the chord from c to c + n
// at the quarter points (the midpoint alone misses an S-bend).
bool Adc::straight(const AnalogNet::Drive &drive, uint64_t c, uint64_t n, double v_from, double v_end) {
    auto span = static_cast<double>(n);
    for (uint64_t k = 1; k < 4; ++k) {
        uint64_t x = k * n / 4;
        double chord = v_from + (v_end - v_from) * static_cast<double>(x) / span;
        if (std::abs(sample(drive, c + x) - chord) > kRampTolerance)
            return false;
    }
    return true;
}

// CHOLD behind tau follows an input a + b s + k e^(-s/lambda) (s the cycles
// past the piece's origin) exactly, from v0 at cycle c to `end`: the ramp's
// response, as follow_ramp, plus k' lambda / (lambda - tau) (e^(-T/lambda) -
// e^(-T/tau)) with k' the exponential's value at c, or k' T/tau e^(-T/tau)
// where the two time constants meet (decisions A12).
static double follow_piece(double v0, const AnalogNet::Piece &p, uint64_t c, uint64_t end, double tau) {
    double s = static_cast<double>(c - p.origin), cycles = static_cast<double>(end - c);
    double a = p.a + p.b * s;
    double decay = std::exp(-cycles / tau);
    double v = follow_ramp(v0, a, p.b, cycles, tau, decay);
    if (p.k == 0)
        return v;
    double k = p.k * std::exp(-s / p.lambda);
    double apart = p.lambda - tau;
    if (std::abs(apart) > 1e-9 * p.lambda)
        return v + k * p.lambda / apart * (std::exp(-cycles / p.lambda) - decay);
    return v + k * cycles / tau * decay;
}

// An input given piece by piece in closed form is followed exactly.
void Adc::settle_pieces(uint64_t from, uint64_t to, const AnalogNet::Drive &drive, double tau) {
    ++continuous_settles_;
    for (uint64_t c = from; c < to;) {
        AnalogNet::Piece p = drive.wave->piece(c);
        if (p.until <= c || p.origin > c)
            throw std::logic_error("A/D: an input's piece at cycle " + std::to_string(c) + " does not hold there");
        uint64_t end = std::min(to, p.until);
        v_hold_ = follow_piece(v_hold_, p, c, end, tau);
        ++closed_pieces_;
        c = end;
    }
}

// e^(-n/tau); that of a whole piece is kept for its tau (one per channel).
double Adc::decay(uint64_t n, uint64_t piece, double tau) {
    if (n != piece)
        return std::exp(-static_cast<double>(n) / tau);
    if (tau != piece_tau_) {
        piece_tau_ = tau;
        piece_decay_ = std::exp(-static_cast<double>(piece) / tau);
    }
    return piece_decay_;
}

// A function-of-time input is taken as piecewise linear: pieces of at most
// 4 tau, halved until straight (down to 1 Tcy), each followed exactly as a
// ramp; history older than 40 tau has decayed below e^-40 (decisions A6).
void Adc::settle_continuous(uint64_t from, uint64_t to, const AnalogNet::Drive &drive, double tau) {
    ++continuous_settles_;
    uint64_t memory = static_cast<uint64_t>(40 * tau) + 1;
    if (to - from > memory)
        from = to - memory;
    uint64_t piece = std::max<uint64_t>(1, static_cast<uint64_t>(4 * tau));
    double v_from = sample(drive, from);
    for (uint64_t c = from; c < to;) {
        uint64_t n = std::min(piece, to - c);
        double v_end = sample(drive, c + n);
        while (n > 1 && !straight(drive, c, n, v_from, v_end)) {
            n /= 2;
            v_end = sample(drive, c + n);
        }
        v_hold_ = follow_ramp(v_hold_, v_from, (v_end - v_from) / static_cast<double>(n), static_cast<double>(n), tau,
                              decay(n, piece, tau));
        c += n;
        v_from = v_end;
    }
}

void Adc::on_net(int channel, uint64_t cycle) {
    if (channel == selected())
        settle(cycle, an(channel).previous());
}

// Before an ADCON0 write: CHOLD follows the input up to now under the old
// channel and ADON.  GO with ADON=0 starts nothing and reads back 0
// (docs/decisions.md A4).
uint8_t Adc::before_adcon0(uint16_t, uint8_t, uint8_t new_value) {
    settle(core_.now(), input());
    if (!((new_value >> b::ADCON0::ADON) & 1))
        new_value = static_cast<uint8_t>(new_value & ~(1u << b::ADCON0::GO));
    return new_value;
}

// Clearing GO or ADON during a conversion aborts it (A4).
void Adc::write_adcon0(uint16_t, uint8_t, uint8_t new_value) {
    bool on = (new_value >> b::ADCON0::ADON) & 1;
    bool go = (new_value >> b::ADCON0::GO) & 1;
    if (converting() && !(on && go))
        core_.cancel(done_);
    else if (!converting() && on && go)
        start();
}

void Adc::write_adcon1(uint16_t, uint8_t, uint8_t) { porta_.set_analog_mask(porta_bits(pcfg().analog)); }

// CHOLD is disconnected at the GO instant and its charge digitised against
// the references as they are then; the result is held until the end.
void Adc::start() {
    uint64_t now = core_.now();
    const Pcfg &p = pcfg();
    double vref_plus = p.vref_plus_an3 ? an(3).voltage(now) : vdd_;
    double vref_minus = p.vref_minus_an2 ? an(2).voltage(now) : vss_;
    result_ = digitise(v_hold_, vref_plus, vref_minus);
    ++conversions_;
    if (tad_ps() < kMinTadPs)
        ++tad_too_short_;
    core_.schedule(done_, now + conversion_cycles());
}

// Code n for inputs from n to n+1 LSb, LSb = (VREF+ - VREF-)/1024
// (docs/decisions.md A2).  References with no span read 0.
uint16_t Adc::digitise(double volts, double vref_plus, double vref_minus) {
    double span = vref_plus - vref_minus;
    if (!(span > 0))
        return 0;
    double code = std::floor((volts - vref_minus) / span * 1024.0);
    return static_cast<uint16_t>(std::clamp(code, 0.0, 1023.0));
}

void Adc::on_done(void *self, uint64_t when) {
    auto *a = static_cast<Adc *>(self);
    a->settled_at_ = when; // CHOLD was disconnected until now
    uint16_t r = a->result_;
    if (a->bus_.bit(sfr::ADCON1, b::ADCON1::ADFM)) {
        a->bus_.set(sfr::ADRESH, static_cast<uint8_t>(r >> 8));
        a->bus_.set(sfr::ADRESL, static_cast<uint8_t>(r));
    } else {
        a->bus_.set(sfr::ADRESH, static_cast<uint8_t>(r >> 2));
        a->bus_.set(sfr::ADRESL, static_cast<uint8_t>((r & 0x03) << 6));
    }
    a->bus_.set_bit(sfr::ADCON0, b::ADCON0::GO, false);
    a->irq_.raise(Irq::AD);
}

} // namespace pic18
