// Rasterising: the reduction of a recorded trace to one span per pixel
// column, so that a pulse shorter than a column still shows.
#pragma once

#include "io/recorder.h"

#include <vector>

namespace scope {

// The cycles a picture shows: [begin, end).
struct Window {
    uint64_t begin = 0, end = 0;
};

// What a digital trace does within one column: the levels it shows.
struct LevelSpan {
    bool low = false, high = false;
};
// Column x covers cycles [begin + x * n / columns, begin + (x + 1) * n / columns),
// n = end - begin; the levels before begin count only for the first column's start.
std::vector<LevelSpan> digital_columns(bool initial, const std::vector<pic18::Edge> &edges, Window w, int columns);

// The lowest and highest value an analog trace has within one column (the
// value held from before the column counts).
struct ValueSpan {
    double min = 0, max = 0;
};
std::vector<ValueSpan> analog_columns(const std::vector<pic18::AnalogSample> &samples, Window w, int columns);

} // namespace scope
