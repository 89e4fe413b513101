// Rasterising: a canvas of palette indices with lines and text, and the
// reduction of a recorded trace to one span per pixel column.
#pragma once

#include "scope/png.h"
#include "io/recorder.h"

#include <string_view>
#include <vector>

namespace scope {

class Canvas {
public:
    Canvas(int width, int height, uint8_t background);
    int width() const { return width_; }
    int height() const { return height_; }
    uint8_t at(int x, int y) const { return pixels_.at(index(x, y)); }

    // Everything is clipped to the canvas; ends are inclusive.
    void set(int x, int y, uint8_t colour);
    void hline(int x0, int x1, int y, uint8_t colour);
    void vline(int x, int y0, int y1, uint8_t colour);
    // The 5x7 font, one pixel between characters; returns the x after it.
    int text(int x, int y, std::string_view s, uint8_t colour);
    static int text_width(std::string_view s);

    IndexedImage image(std::vector<std::array<uint8_t, 3>> palette) const;

private:
    std::size_t index(int x, int y) const;

    int width_, height_;
    std::vector<uint8_t> pixels_;
};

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
