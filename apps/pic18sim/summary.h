// What a run of the pic18sim runner reports, as text for people and as JSON.
#pragma once

#include "io/serial_line.h"
#include "mcu/system.h"

#include <optional>
#include <ostream>
#include <string>

namespace pic18 {

// The far end of mcu0's USART when it is a pseudo-terminal (--usart-pty).
struct FarEndFigures {
    std::string pty;
    double baud; // 0: the firmware's own rate
    SerialLineStats line;
    uint64_t dropped; // bytes the host did not take
};

// The CAN bus (--can-bitrate).
struct CanFigures {
    uint64_t bit_ns;
    uint64_t frames; // frames delivered (each once)
    std::string log; // the candump file, or empty
};

struct RunFigures {
    uint64_t cycles;     // per MCU
    double wall_seconds; // host time spent running
    std::optional<FarEndFigures> far_end = std::nullopt;
    bool stopped_by_signal = false;
    std::optional<CanFigures> can = std::nullopt;
};

void print_text_summary(std::ostream &out, System &sys, const RunFigures &run);
// One MCU's part of the text summary: ISRs, lost interrupts, peripherals,
// fast-forward share of `cycles`, warnings.
void print_mcu_summary(std::ostream &out, Mcu &m, uint64_t cycles);
void print_json_summary(std::ostream &out, System &sys, const RunFigures &run);

} // namespace pic18
