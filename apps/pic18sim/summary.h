// What a run of the pic18sim runner reports, as text for people and as JSON.
#pragma once

#include "system.h"

#include <ostream>

namespace pic18 {

struct RunFigures {
    uint64_t cycles;     // per MCU
    double wall_seconds; // host time spent running
};

void print_text_summary(std::ostream &out, System &sys, const RunFigures &run);
void print_json_summary(std::ostream &out, System &sys, const RunFigures &run);

} // namespace pic18
