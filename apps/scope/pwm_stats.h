// Period and pulse-width statistics of a PWM pin from its recorded edges.
#pragma once

#include "io/recorder.h"

#include <cstdint>
#include <vector>

namespace scope {

// Intervals in cycles; all zero when there are none.
struct Spread {
    std::size_t count = 0;
    uint64_t min = 0, max = 0;
    double mean = 0;
    uint64_t jitter() const { return max - min; }
};

struct PwmStats {
    Spread period; // rising edge to the next rising edge
    Spread width;  // rising edge to the next falling edge
};

// A pin high from the start has a first pulse of unknown width: it is left out.
PwmStats pwm_stats(bool initial, const std::vector<pic18::Edge> &edges);

} // namespace scope
