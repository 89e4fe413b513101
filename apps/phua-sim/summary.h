// phua-sim's summary: the run, the pty, the bus, each unit (PWM, state,
// CAN), the master's serial and CAN counters and every MCU's interrupts,
// as text for people and as one JSON object (keys: docs/phua-sim.md).
#pragma once

#include "io/serial_line.h"
#include "phua-sim/monitor.h"

#include <ostream>
#include <string>

namespace phua {

struct PtyFigures {
    std::string path;
    pic18::SerialLineStats line;
    uint64_t dropped; // bytes the host did not take
};

struct RunReport {
    uint64_t cycles;
    double wall_seconds;
    bool stopped_by_signal;
    PtyFigures pty;
    std::string can_log; // or empty
};

void print_text_summary(std::ostream &out, pic18::Robot &robot, const Monitor &mon, const RunReport &run);
void print_json_summary(std::ostream &out, pic18::Robot &robot, const Monitor &mon, const RunReport &run);

} // namespace phua
