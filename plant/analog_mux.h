// A 4051-style 8:1 analog multiplexer (74HC4051 class), an external part on
// the board: select inputs A, B, C (and optionally INH) on MCU pins, eight
// channel inputs Y0..Y7 and the common output Z, wired to an ADC input.
// The output presents the selected channel's voltage behind its source
// resistance plus the switch's on-resistance.  Switching is break-before-
// make: after a select change the old channel opens t_off later (the output
// floats) and the new one closes t_on later (docs/decisions.md X1, X2).
#pragma once

#include "kernel/analog.h"
#include "kernel/core.h"
#include "kernel/pin.h"

#include <array>

namespace pic18 {

// Defaults: Nexperia 74HC4051 data sheet Rev. 9 (2017) at VCC = 4.5 V, VEE = 0
// V: RON(peak) typical (Table 6), ton/toff Sn to Vos maximum over -40..125 C
// (Table 9).  A slower part (a CD4051 at 5 V, or a low supply) is a spec.
struct AnalogMuxSpec {
    double on_ohms = 100;       // RON
    uint64_t t_off_ps = 68'000; // select change to the old switch open
    uint64_t t_on_ps = 83'000;  // select change to the new switch closed
};

class AnalogMux {
public:
    static constexpr int kChannels = 8;
    static constexpr int kNone = -1;

    // `core` and `tcy_ps` are those of the MCU whose pins drive the selects.
    AnalogMux(Core &core, uint64_t tcy_ps, Pin &a, Pin &b, Pin &c, AnalogNet &z, Pin *inh = nullptr,
              AnalogMuxSpec spec = {});

    AnalogNet &channel(int y) { return inputs_.at(static_cast<std::size_t>(y)); }
    // The channel connected to Z now, or kNone while switching or inhibited.
    int connected() const { return connected_; }
    uint64_t t_off_cycles() const { return t_off_; }
    uint64_t t_on_cycles() const { return t_on_; }
    double on_ohms() const { return spec_.on_ohms; }

private:
    int addressed() const;
    void on_select(uint64_t cycle);
    void on_input(int y, uint64_t cycle);
    static void on_open(void *self, uint64_t when);
    static void on_close(void *self, uint64_t when);
    void connect(uint64_t cycle);

    Core &core_;
    AnalogMuxSpec spec_;
    uint64_t t_off_, t_on_;
    Pin &a_, &b_, &c_;
    Pin *inh_;
    AnalogNet &z_;
    std::array<AnalogNet, kChannels> inputs_{AnalogNet("Y0"), AnalogNet("Y1"), AnalogNet("Y2"), AnalogNet("Y3"),
                                             AnalogNet("Y4"), AnalogNet("Y5"), AnalogNet("Y6"), AnalogNet("Y7")};
    Event open_, close_;
    int connected_ = kNone;
    int target_ = kNone;
};

} // namespace pic18
