// The scope's picture, drawn with Cairo: one lane per trace (digital as a
// 0/1 trace, analog as a line scaled to its own range), labels on the
// left, a time axis at the bottom.
#pragma once

#include "io/recorder.h"
#include "scope/png.h"
#include "scope/raster.h"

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
// Where the time axis' columns start, and the lanes' heights.
constexpr int kPlotLeft = 100, kPlotTop = 20, kDigitalLane = 28, kAnalogLane = 72;

// The colours, for the picture and for tests that look at it.
constexpr Rgb kInk{0, 0, 0}, kDigitalInk{20, 60, 170}, kAnalogInk{200, 40, 30};

// The window of cycles drawn (begin < end); `tcy_ps` labels the axis in
// time from the run's start.
Picture render_plot(const std::vector<PlotTrace> &traces, Window w, uint64_t tcy_ps, const std::string &title);

// The axis' tick step in seconds: 1, 2 or 5 times a power of ten giving at
// most ten steps over `seconds`.
double tick_step(double seconds);

} // namespace scope
