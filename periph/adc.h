// The 10-bit A/D converter (datasheet chapter "10-bit Analog-to-Digital
// Converter (A/D) Module"): channels AN0..AN4 (RA0-RA3, RA5), references
// VDD/VSS or AN3 (VREF+) / AN2 (VREF-) chosen by PCFG, which also chooses
// which pins are analog (they read 0 in PORTA).
//
// The holding capacitor CHOLD tracks the selected channel through the
// source's resistance and the part's RIC + RSS whenever ADON=1 and no
// conversion runs: V(t) = Vin + (Vprev - Vin) e^(-t/tau), tau = CHOLD (RIC +
// RSS + Rsource).  Setting GO disconnects it and digitises its charge (a
// conversion started before the input settled reads the partial charge).
// The result lands in ADRESH:ADRESL (ADFM justification), GO/DONE clears and
// ADIF is set in the Q4 12 TAD after the GO write's, so that the instruction
// 12 TAD + 1 Tcy after the GO write is the first to see them (docs/decisions.md
// A1).  Clearing GO aborts and keeps the previous result.
#pragma once

#include "kernel/analog.h"
#include "kernel/core.h"
#include "kernel/sfr_bus.h"
#include "periph/interrupts.h"
#include "periph/ports.h"

#include <array>

namespace pic18 {

class Adc {
public:
    static constexpr int kChannels = 5;
    static constexpr unsigned kTadPerConversion = 12;
    static constexpr uint64_t kMinTadPs = 1'600'000; // electrical spec minimum TAD
    static constexpr uint64_t kRcTadPs = 4'000'000;  // internal A/D RC oscillator, typical
    static constexpr double kCHold = 120e-12;        // fact sheet 5.2
    static constexpr double kRic = 1e3;
    static constexpr double kRss = 7e3; // at VDD = 5 V
    // A function-of-time input is taken as linear where it is this close (V).
    static constexpr double kRampTolerance = 1e-6;

    Adc(Core &core, SfrBus &bus, InterruptController &irq, Port &porta, uint64_t tcy_ps);

    AnalogNet &an(int channel) { return nets_.at(static_cast<std::size_t>(channel)); }
    // The supply pins, the references when PCFG does not select AN3/AN2.
    void set_supply(double vdd, double vss) { vdd_ = vdd, vss_ = vss; }

    // From the GO write's cycle to the first that sees the result, in Tcy,
    // under the current ADCS setting.
    uint64_t conversion_cycles() const;
    uint64_t tad_ps() const;
    // TAD in Tosc, or 0 for the internal RC oscillator.
    unsigned tad_tosc() const;
    // Conversions started with TAD under the 1.6 us minimum; they still convert.
    uint64_t tad_too_short() const { return tad_too_short_; }
    uint64_t conversions() const { return conversions_; }
    // The work of following function-of-time inputs (decisions A6, A12):
    // settles over one, the wave's evaluations in them (sampled waves), and
    // the closed-form pieces followed (waves given piece by piece).
    uint64_t continuous_settles() const { return continuous_settles_; }
    uint64_t wave_evaluations() const { return wave_evaluations_; }
    uint64_t closed_pieces() const { return closed_pieces_; }
    // The holding capacitor's voltage as of now.
    double hold_voltage();
    bool converting() const { return done_.armed(); }

private:
    struct Pcfg {
        uint8_t analog; // bit n set: ANn analog
        bool vref_plus_an3;
        bool vref_minus_an2;
    };
    static const std::array<Pcfg, 16> kPcfg;

    uint8_t before_adcon0(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_adcon0(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_adcon1(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void on_net(int channel, uint64_t cycle);
    static void on_done(void *self, uint64_t when);

    const Pcfg &pcfg() const;
    int selected() const;
    const AnalogNet::Drive &input() const;
    bool tracking() const;
    void settle(uint64_t to, const AnalogNet::Drive &drive);
    void settle_continuous(uint64_t from, uint64_t to, const AnalogNet::Drive &drive, double tau_cycles);
    void settle_pieces(uint64_t from, uint64_t to, const AnalogNet::Drive &drive, double tau_cycles);
    double sample(const AnalogNet::Drive &drive, uint64_t cycle);
    bool straight(const AnalogNet::Drive &drive, uint64_t c, uint64_t n, double v_from, double v_end);
    double decay(uint64_t n, uint64_t piece, double tau_cycles);
    void start();
    static uint16_t digitise(double volts, double vref_plus, double vref_minus);

    Core &core_;
    SfrBus &bus_;
    InterruptController &irq_;
    Port &porta_;
    uint64_t tcy_ps_;
    std::array<AnalogNet, kChannels> nets_{AnalogNet("AN0"), AnalogNet("AN1"), AnalogNet("AN2"), AnalogNet("AN3"),
                                           AnalogNet("AN4")};
    Event done_;
    double vdd_ = 5.0, vss_ = 0.0;
    double v_hold_ = 0.0; // CHOLD's voltage as of settled_at_ (0 V at power-on)
    uint64_t settled_at_ = 0;
    uint16_t result_ = 0; // the conversion in progress
    uint64_t tad_too_short_ = 0;
    uint64_t conversions_ = 0;
    uint64_t continuous_settles_ = 0, wave_evaluations_ = 0, closed_pieces_ = 0;
    double piece_tau_ = 0, piece_decay_ = 0; // e^(-piece/tau) for the last tau
};

} // namespace pic18
