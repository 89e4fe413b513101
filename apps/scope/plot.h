// The scope's picture, drawn with Cairo: one lane per trace (digital as a
// 0/1 trace, analog as a line scaled to its own range), labels on the
// left, a time axis at the bottom.
#pragma once

#include "io/recorder.h"
#include "scope/png.h"
#include "scope/raster.h"

#include <optional>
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

// A lane of the picture, column by column: a digital trace's levels or an
// analog trace's values (the other vector is empty).
struct PlotLane {
    std::string name;
    std::vector<LevelSpan> levels;
    std::vector<ValueSpan> values;
};

// The lanes of the window `w`, built as the run goes from the traces'
// recorders: what the picture needs and nothing more.
class PlotColumns {
public:
    // Before the run: the recorders' first values are the traces' own.
    PlotColumns(const std::vector<PlotTrace> &traces, Window w);
    // The changes before `cycle` not taken yet (the recorders keep
    // everything from the last call's cycle on until this one).
    void take_before(uint64_t cycle);
    std::vector<PlotLane> lanes() const;

private:
    struct Lane {
        const PlotTrace *trace;
        std::optional<DigitalColumns> digital;
        std::optional<AnalogColumns> analog;
    };
    std::vector<Lane> lanes_;
    uint64_t taken_ = 0; // every change before it has been taken
};

// The window of cycles drawn (begin < end); `tcy_ps` labels the axis in
// time from the run's start.
Picture render_plot(const std::vector<PlotLane> &lanes, Window w, uint64_t tcy_ps, const std::string &title);

// The axis' tick step in seconds: 1, 2 or 5 times a power of ten giving at
// most ten steps over `seconds`.
double tick_step(double seconds);

} // namespace scope
