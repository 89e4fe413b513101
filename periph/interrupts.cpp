#include "periph/interrupts.h"
#include "kernel/host_time.h"

#include "pic18/sfr_map.h"

#include <algorithm>
#include <stdexcept>

namespace pic18 {

namespace b = pic18::bits;

struct InterruptController::Source {
    const char *name;
    uint16_t flag_reg;
    uint8_t flag_bit;
    uint16_t enable_reg;
    uint8_t enable_bit;
    uint16_t priority_reg; // 0: always high priority (INT0)
    uint8_t priority_bit;
    bool peripheral; // gated by PEIE in compatibility mode
};

// In the order of enum Irq.  Datasheet section "Interrupts", registers 8-1..8-13.
const std::array<InterruptController::Source, kIrqCount> InterruptController::kSources = {{
    {"INT0", sfr::INTCON, b::INTCON::INT0IF, sfr::INTCON, b::INTCON::INT0IE, 0, 0, false},
    {"TMR0", sfr::INTCON, b::INTCON::TMR0IF, sfr::INTCON, b::INTCON::TMR0IE, sfr::INTCON2, b::INTCON2::TMR0IP, false},
    {"RB", sfr::INTCON, b::INTCON::RBIF, sfr::INTCON, b::INTCON::RBIE, sfr::INTCON2, b::INTCON2::RBIP, false},
    {"INT1", sfr::INTCON3, b::INTCON3::INT1IF, sfr::INTCON3, b::INTCON3::INT1IE, sfr::INTCON3, b::INTCON3::INT1IP,
     false},
    {"INT2", sfr::INTCON3, b::INTCON3::INT2IF, sfr::INTCON3, b::INTCON3::INT2IE, sfr::INTCON3, b::INTCON3::INT2IP,
     false},
    {"TMR1", sfr::PIR1, b::PIR1::TMR1IF, sfr::PIE1, b::PIE1::TMR1IE, sfr::IPR1, b::IPR1::TMR1IP, true},
    {"TMR2", sfr::PIR1, b::PIR1::TMR2IF, sfr::PIE1, b::PIE1::TMR2IE, sfr::IPR1, b::IPR1::TMR2IP, true},
    {"CCP1", sfr::PIR1, b::PIR1::CCP1IF, sfr::PIE1, b::PIE1::CCP1IE, sfr::IPR1, b::IPR1::CCP1IP, true},
    {"SSP", sfr::PIR1, b::PIR1::SSPIF, sfr::PIE1, b::PIE1::SSPIE, sfr::IPR1, b::IPR1::SSPIP, true},
    {"TX", sfr::PIR1, b::PIR1::TXIF, sfr::PIE1, b::PIE1::TXIE, sfr::IPR1, b::IPR1::TXIP, true},
    {"RC", sfr::PIR1, b::PIR1::RCIF, sfr::PIE1, b::PIE1::RCIE, sfr::IPR1, b::IPR1::RCIP, true},
    {"AD", sfr::PIR1, b::PIR1::ADIF, sfr::PIE1, b::PIE1::ADIE, sfr::IPR1, b::IPR1::ADIP, true},
    {"TMR3", sfr::PIR2, b::PIR2::TMR3IF, sfr::PIE2, b::PIE2::TMR3IE, sfr::IPR2, b::IPR2::TMR3IP, true},
    {"LVD", sfr::PIR2, b::PIR2::LVDIF, sfr::PIE2, b::PIE2::LVDIE, sfr::IPR2, b::IPR2::LVDIP, true},
    {"BCL", sfr::PIR2, b::PIR2::BCLIF, sfr::PIE2, b::PIE2::BCLIE, sfr::IPR2, b::IPR2::BCLIP, true},
    {"EE", sfr::PIR2, b::PIR2::EEIF, sfr::PIE2, b::PIE2::EEIE, sfr::IPR2, b::IPR2::EEIP, true},
    {"RXB0", sfr::PIR3, b::PIR3::RXB0IF, sfr::PIE3, b::PIE3::RXB0IE, sfr::IPR3, b::IPR3::RXB0IP, true},
    {"RXB1", sfr::PIR3, b::PIR3::RXB1IF, sfr::PIE3, b::PIE3::RXB1IE, sfr::IPR3, b::IPR3::RXB1IP, true},
    {"TXB0", sfr::PIR3, b::PIR3::TXB0IF, sfr::PIE3, b::PIE3::TXB0IE, sfr::IPR3, b::IPR3::TXB0IP, true},
    {"TXB1", sfr::PIR3, b::PIR3::TXB1IF, sfr::PIE3, b::PIE3::TXB1IE, sfr::IPR3, b::IPR3::TXB1IP, true},
    {"TXB2", sfr::PIR3, b::PIR3::TXB2IF, sfr::PIE3, b::PIE3::TXB2IE, sfr::IPR3, b::IPR3::TXB2IP, true},
    {"ERR", sfr::PIR3, b::PIR3::ERRIF, sfr::PIE3, b::PIE3::ERRIE, sfr::IPR3, b::IPR3::ERRIP, true},
    {"WAK", sfr::PIR3, b::PIR3::WAKIF, sfr::PIE3, b::PIE3::WAKIE, sfr::IPR3, b::IPR3::WAKIP, true},
    {"IRX", sfr::PIR3, b::PIR3::IRXIF, sfr::PIE3, b::PIE3::IRXIE, sfr::IPR3, b::IPR3::IRXIP, true},
}};

InterruptController::InterruptController(Core &core, SfrBus &bus) : core_(core), bus_(bus) {
    constexpr SfrWriteFn w = wr<&InterruptController::write_control>;
    // Reset values: INTCON2 1111 -1-1 = 0xF5 (bits 3 and 1 unimplemented,
    // read 0), IPR 0xFF (all high priority), RCON 0x1C
    // (POR: RI, TO, PD set; POR, BOR cleared), the rest 0.
    bus_.define(this, {
                          {sfr::INTCON, 0x00, rw(0xFF), nullptr, w},
                          {sfr::INTCON2, 0xF5, rw(0xF5), nullptr, w},
                          {sfr::INTCON3, 0xC0, rw(0xDB), nullptr, w},
                          {sfr::PIR1, 0x00, rw(0xCF), nullptr, w}, // RCIF, TXIF are read-only status
                          {sfr::PIE1, 0x00, rw(0xFF), nullptr, w},
                          {sfr::IPR1, 0xFF, rw(0xFF), nullptr, w},
                          {sfr::PIR2, 0x00, rw(0x1E), nullptr, w},
                          {sfr::PIE2, 0x00, rw(0x1E), nullptr, w},
                          {sfr::IPR2, 0x1E, rw(0x1E), nullptr, w},
                          {sfr::PIR3, 0x00, rw(0xFF), nullptr, w},
                          {sfr::PIE3, 0x00, rw(0xFF), nullptr, w},
                          {sfr::IPR3, 0xFF, rw(0xFF), nullptr, w},
                          {sfr::RCON, 0x1C, rw(0x93), nullptr, w},
                      });
    core_.set_interrupt_hook(this);
    build_groups();
}

const char *InterruptController::name(Irq source) { return kSources[static_cast<std::size_t>(source)].name; }

bool InterruptController::flag(Irq source) const {
    const Source &s = kSources[static_cast<std::size_t>(source)];
    return bus_.bit(s.flag_reg, s.flag_bit);
}

void InterruptController::raise(Irq source) {
    const Source &s = kSources[static_cast<std::size_t>(source)];
    ++raised_[static_cast<std::size_t>(source)];
    // A disabled source's flag is a status the firmware may ignore (decisions T4).
    if (bus_.bit(s.flag_reg, s.flag_bit) && bus_.bit(s.enable_reg, s.enable_bit))
        ++lost_[static_cast<std::size_t>(source)];
    bus_.set_bit(s.flag_reg, s.flag_bit, true);
    evaluate(groups_of(s.flag_reg));
}

void InterruptController::clear(Irq source) {
    const Source &s = kSources[static_cast<std::size_t>(source)];
    bus_.set_bit(s.flag_reg, s.flag_bit, false);
    evaluate(groups_of(s.flag_reg));
}

void InterruptController::write_control(uint16_t addr, uint8_t, uint8_t) { evaluate(groups_of(addr)); }

// Sources sharing flag, enable and priority registers are handled as bit
// masks; every such set of registers keeps the enable and priority bit of a
// source at one fixed offset from its flag bit, checked here.
void InterruptController::build_groups() {
    auto end = groups_.begin();
    for (const Source &s : kSources) {
        int enable_shift = s.enable_bit - s.flag_bit;
        int priority_shift = s.priority_reg ? s.priority_bit - s.flag_bit : 0;
        auto g = std::find_if(groups_.begin(), end,
                              [&](const Group &x) { return x.flag_reg == s.flag_reg && x.enable_reg == s.enable_reg; });
        if (g == end) {
            if (end == groups_.end())
                throw std::logic_error("more interrupt groups than a mask holds");
            g = end++;
            g->flag_reg = s.flag_reg, g->enable_reg = s.enable_reg, g->peripheral = s.peripheral;
            g->enable_shift = enable_shift;
            g->flags = bus_.cell(s.flag_reg), g->enables = bus_.cell(s.enable_reg);
        }
        if (g->enable_shift != enable_shift || g->peripheral != s.peripheral)
            throw std::logic_error("interrupt sources of one flag register laid out differently");
        uint8_t bit = static_cast<uint8_t>(1u << s.flag_bit);
        g->flag_mask |= bit;
        if (!s.priority_reg) {
            g->always_high |= bit;
        } else if (!g->priority_reg) {
            g->priority_reg = s.priority_reg, g->priority_shift = priority_shift;
            g->priorities = bus_.cell(s.priority_reg);
        } else if (g->priority_reg != s.priority_reg || g->priority_shift != priority_shift) {
            throw std::logic_error("interrupt priorities of one flag register laid out differently");
        }
    }
    n_groups_ = static_cast<std::size_t>(end - groups_.begin());
    for (std::size_t g = 0; g < n_groups_; ++g) {
        auto bit = static_cast<uint8_t>(1u << g);
        for (uint16_t reg : {groups_[g].flag_reg, groups_[g].enable_reg, groups_[g].priority_reg})
            if (reg)
                groups_of_[reg - SfrBus::kBase] |= bit;
        if (groups_[g].peripheral)
            peripheral_groups_ |= bit;
    }
    intcon_ = bus_.cell(sfr::INTCON), rcon_ = bus_.cell(sfr::RCON);
}

namespace {
unsigned align(unsigned reg_value, int shift) { return shift >= 0 ? reg_value >> shift : reg_value << -shift; }
} // namespace

void InterruptController::refresh_group(std::size_t i) {
    const Group &g = groups_[i];
    auto bit = static_cast<uint8_t>(1u << i);
    any_ &= ~bit, high_ &= ~bit, low_ &= ~bit;
    unsigned pending = *g.flags & g.flag_mask & align(*g.enables, g.enable_shift);
    if (!pending)
        return;
    unsigned priority = g.priorities ? align(*g.priorities, g.priority_shift) : 0;
    unsigned high_bits = pending & (g.always_high | priority);
    any_ |= bit;
    if (high_bits)
        high_ |= bit;
    if (pending & ~high_bits)
        low_ |= bit;
}

// What the registers ask for now: which vectors have a request (flag and
// enable) and which would vector under the global enables.  `changed`: the
// groups whose registers may have changed since the last call (groups_of_
// holds only groups that exist).
void InterruptController::refresh(uint8_t changed) {
    for (unsigned m = changed; m; m &= m - 1)
        refresh_group(static_cast<std::size_t>(__builtin_ctz(m)));
    bool gieh = (*intcon_ >> b::INTCON::GIEH) & 1, giel = (*intcon_ >> b::INTCON::GIEL) & 1;
    if (!((*rcon_ >> b::RCON::IPEN) & 1)) {
        bool core_source = any_ & ~peripheral_groups_, peripheral = any_ & peripheral_groups_;
        requested_ = {any_ != 0, false}; // every group asking asks on one vector or the other
        wanted_ = {gieh && (core_source || (giel && peripheral)), false}; // GIEL is PEIE here
    } else {
        requested_ = {high_ != 0, low_ != 0};
        wanted_ = {gieh && high_, gieh && giel && low_};
    }
}

// Called whenever a flag, an enable or a priority may have changed.  A
// vector's request dates from the first cycle one of its sources had flag and
// enable set, so time spent with GIE off, or in another ISR, counts as latency.
void InterruptController::evaluate(uint8_t changed) {
    refresh(changed);
    for (int v = 0; v < 2; ++v) {
        if (!requested_[v])
            requested_at_[v] = kNever;
        else if (requested_at_[v] == kNever)
            requested_at_[v] = core_.now();
    }
    if (wanted_[0] || wanted_[1])
        core_.request_attention(core_.now());
}

bool InterruptController::poll() {
    for (Vector v : {Vector::High, Vector::Low}) {
        if (wanted_[static_cast<int>(v)]) {
            service(v);
            return true;
        }
    }
    return false;
}

// Vectoring clears GIEH (GIE) or GIEL, the ISR runs nested on the interrupted
// code's stack, and RETFIE sets the bit again.
void InterruptController::service(Vector v) {
    int i = static_cast<int>(v);
    unsigned gie_bit = (v == Vector::High) ? b::INTCON::GIEH : b::INTCON::GIEL;
    if (!isr_[i] && !context_isr_[i]) {
        fault_ = std::string("interrupt taken on the ") + (v == Vector::High ? "high" : "low") +
                 "-priority vector, but the firmware has no such ISR";
        core_.note_fault();
        bus_.set_bit(sfr::INTCON, gie_bit, false);
        refresh(0);
        return;
    }
    bus_.set_bit(sfr::INTCON, gie_bit, false);
    // GIEH (GIE) off masks both vectors, GIEL only the low one.
    wanted_ = v == Vector::High ? std::array<bool, 2>{false, false} : std::array<bool, 2>{wanted_[0], false};
    uint64_t requested = requested_at_[i];
    requested_at_[i] = kNever;
    core_.set_now(core_.now() + kLatency);
    uint64_t entry = core_.now();
    uint64_t end;
    {
        host_time::Scope firmware(host_time::Area::Firmware);
        end = context_isr_[i] ? context_isr_[i](isr_ctx_[i], v) : (isr_[i](), core_.now());
    }
    uint64_t took = end - entry;
    IsrStats &st = stats_[i];
    ++st.count;
    st.total_cycles += took;
    st.min_cycles = std::min(st.min_cycles, took);
    st.max_cycles = std::max(st.max_cycles, took);
    uint64_t latency = entry - std::min(requested, entry - kLatency);
    st.worst_latency = std::max(st.worst_latency, latency);
    IsrPeaks &pk = peaks_[i];
    pk.max_cycles = std::max(pk.max_cycles, took);
    pk.worst_latency = std::max(pk.worst_latency, latency);
    bus_.set_bit(sfr::INTCON, gie_bit, true);
    evaluate(0); // GIE alone: what the ISR changed came through raise, clear or a write
}

} // namespace pic18
