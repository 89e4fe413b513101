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
// Built as the run goes: fed a trace's edges in time order, it keeps only
// the columns.
class DigitalColumns {
public:
    DigitalColumns(bool initial, Window w, int columns);
    void add(const pic18::Edge &e);
    // Every column, those after the last edge showing the level then.
    std::vector<LevelSpan> columns() const;

private:
    void mark() { (level_ ? out_[x_].high : out_[x_].low) = true; }

    Window w_;
    int columns_;
    std::vector<LevelSpan> out_;
    std::size_t x_ = 0;    // the column the next edge may fall in
    bool started_ = false; // column x_ shows the level it starts with
    bool level_;
};

// The lowest and highest value an analog trace has within one column (the
// value held from before the column counts).  Built as the run goes from a
// trace's samples in time order, the first the value held from the start.
struct ValueSpan {
    double min = 0, max = 0;
};

class AnalogColumns {
public:
    AnalogColumns(double first, Window w, int columns);
    void add(const pic18::AnalogSample &s);
    std::vector<ValueSpan> columns() const;

private:
    void open();

    Window w_;
    int columns_;
    std::vector<ValueSpan> out_;
    std::size_t x_ = 0;
    bool begun_ = false; // past the window's begin: span_ is column x_'s
    double held_;
    ValueSpan span_;
};

// The same for a whole recording.
std::vector<LevelSpan> digital_columns(bool initial, const std::vector<pic18::Edge> &edges, Window w, int columns);
std::vector<ValueSpan> analog_columns(const std::vector<pic18::AnalogSample> &samples, Window w, int columns);

} // namespace scope
