// The PIC18 interrupt controller: INTCON/INTCON2/INTCON3, PIR/PIE/IPR 1-3 and
// RCON.IPEN.  Compatibility mode (IPEN=0): one vector, GIE and PEIE.
// Priority mode (IPEN=1): GIEH/GIEL, IPR bits choose the vector, a high ISR
// preempts a low one and not the reverse.  Peripherals raise their flag
// through raise(); a flag raised while still set, its interrupt enabled,
// is a lost interrupt.
#pragma once

#include "kernel/core.h"
#include "kernel/sfr_bus.h"

#include <array>
#include <cstdint>
#include <string>
#include <utility>

namespace pic18 {

enum class Irq : uint8_t {
    INT0,
    TMR0,
    RB,
    INT1,
    INT2,
    TMR1,
    TMR2,
    CCP1,
    SSP,
    TX,
    RC,
    AD,
    TMR3,
    LVD,
    BCL,
    EE,
    RXB0,
    RXB1,
    TXB0,
    TXB1,
    TXB2,
    ERR,
    WAK,
    IRX,
    Count
};
inline constexpr std::size_t kIrqCount = static_cast<std::size_t>(Irq::Count);

enum class Vector : uint8_t { High, Low };

struct IsrStats {
    uint64_t count = 0;
    uint64_t total_cycles = 0;
    uint64_t min_cycles = kNever;
    uint64_t max_cycles = 0;
    uint64_t worst_latency = 0; // from the request to the first vector instruction
};

// The worst ISR and latency since the last InterruptController::take_peaks:
// a reader that reports interval by interval (the LCM telemetry) needs
// them, and the run's maxima cannot give them back.
struct IsrPeaks {
    uint64_t max_cycles = 0;
    uint64_t worst_latency = 0;
};

class InterruptController : public InterruptHook {
public:
    // The Tcy from an interrupt request to the first instruction at the vector
    // (docs/decisions.md).
    static constexpr uint64_t kLatency = 3;
    using Isr = void (*)();
    // An ISR with a context (the instruction-set core, isa/cpu.h): returns
    // the cycle the ISR ended at, which may differ from now() when the
    // interrupted code's remaining cycles were already charged.
    using ContextIsr = uint64_t (*)(void *ctx, Vector v);

    InterruptController(Core &core, SfrBus &bus);

    void set_isr(Vector v, Isr isr) { isr_[static_cast<int>(v)] = isr; }
    void set_isr(Vector v, ContextIsr isr, void *ctx) {
        context_isr_[static_cast<int>(v)] = isr, isr_ctx_[static_cast<int>(v)] = ctx;
    }
    // A peripheral sets its flag.
    void raise(Irq source);
    // A peripheral whose flag is a status (TXIF, RCIF) clears it.
    void clear(Irq source);
    bool flag(Irq source) const;

    bool poll() override;
    // A source has its flag and its enable bit set, whatever GIE/GIEH,
    // PEIE/GIEL and the priorities say: what wakes the part from Sleep.
    bool requested() const { return requested_[0] || requested_[1]; }
    // The next poll would vector.
    bool wanted() const { return wanted_[0] || wanted_[1]; }

    const IsrStats &stats(Vector v) const { return stats_[static_cast<int>(v)]; }
    // The peaks since the last call, which starts the next interval.
    IsrPeaks take_peaks(Vector v) { return std::exchange(peaks_[static_cast<int>(v)], IsrPeaks{}); }
    uint64_t lost(Irq source) const { return lost_[static_cast<std::size_t>(source)]; }
    uint64_t raised(Irq source) const { return raised_[static_cast<std::size_t>(source)]; }
    static const char *name(Irq source);
    // The reason the run must stop (an interrupt with no ISR), or empty.
    const std::string &fault() const { return fault_; }

private:
    struct Source;
    static const std::array<Source, kIrqCount> kSources;
    struct Group {
        uint16_t flag_reg, enable_reg, priority_reg; // priority_reg 0: none in the group has one
        uint8_t flag_mask, always_high;              // always_high: sources with no priority bit (INT0)
        bool peripheral;
        int enable_shift, priority_shift;            // register bit = flag bit + shift
        const uint8_t *flags, *enables, *priorities; // the registers' values in the bus
    };
    std::array<Group, 8> groups_{};
    std::size_t n_groups_ = 0;
    // The groups (bit g: groups_[g]) whose registers ask for an interrupt,
    // one of high and one of low priority; each group's bits are recomputed
    // only when a change touches its registers.
    uint8_t any_ = 0, high_ = 0, low_ = 0;
    uint8_t peripheral_groups_ = 0;
    const uint8_t *intcon_, *rcon_; // GIEH/GIEL and IPEN, read on every refresh
    // By SFR (address - SfrBus::kBase): the groups reading it, as a bit mask.
    std::array<uint8_t, 256> groups_of_{};
    void build_groups();
    void refresh_group(std::size_t g);
    void refresh(uint8_t changed);
    uint8_t groups_of(uint16_t addr) const { return groups_of_[addr - SfrBus::kBase]; }

    void write_control(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void evaluate(uint8_t changed);
    void service(Vector v);

    Core &core_;
    SfrBus &bus_;
    std::array<Isr, 2> isr_{};
    std::array<ContextIsr, 2> context_isr_{};
    std::array<void *, 2> isr_ctx_{};
    std::array<IsrStats, 2> stats_{};
    std::array<IsrPeaks, 2> peaks_{};
    std::array<uint64_t, 2> requested_at_{kNever, kNever};
    std::array<bool, 2> requested_{}; // by vector: a source has flag and enable set
    std::array<bool, 2> wanted_{};    // ... and the global enables let it vector
    std::array<uint64_t, kIrqCount> lost_{};
    std::array<uint64_t, kIrqCount> raised_{};
    std::string fault_;
};

} // namespace pic18
