// The scope's picture: one lane per trace (digital as a 0/1 trace, analog
// as a line scaled to its own range), labels on the left, a time axis at
// the bottom.
#pragma once

#include "scope/png.h"
#include "scope/raster.h"
#include "io/recorder.h"

#include <string>
#include <vector>

namespace scope {

// Exactly one of the two recorders is set.
struct PlotTrace {
    std::string name;
    const pic18::EdgeRecorder *digital = nullptr;
    const pic18::AnalogRecorder *analog = nullptr;
};

constexpr int kPlotColumns = 1000; // pixels across the time axis

// The window of cycles drawn (begin < end); `tcy_ps` labels the axis in
// time from the run's start.
IndexedImage render_plot(const std::vector<PlotTrace> &traces, Window w, uint64_t tcy_ps, const std::string &title);

// The axis' tick step in seconds: 1, 2 or 5 times a power of ten giving at
// most ten steps over `seconds`.
double tick_step(double seconds);

} // namespace scope
