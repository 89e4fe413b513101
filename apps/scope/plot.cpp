#include "scope/plot.h"

#include "scope/raster.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace scope {

namespace {

enum Colour : uint8_t { kBackground, kInk, kGrid, kDigital, kAnalog, kRule };
const std::vector<std::array<uint8_t, 3>> kPalette{
    {255, 255, 255}, {0, 0, 0}, {225, 225, 225}, {20, 60, 170}, {200, 40, 30}, {150, 150, 150}};

constexpr int kLeft = 100, kRight = 16, kTitle = 20, kAxis = 30;
constexpr int kDigitalLane = 28, kAnalogLane = 72;

int lane_height(const PlotLane &l) { return l.values.empty() ? kDigitalLane : kAnalogLane; }

std::string format(const char *f, double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

void draw_digital(Canvas &c, const std::vector<LevelSpan> &cols, int top) {
    int high = top + 5, low = top + kDigitalLane - 7;
    for (int x = 0; x < kPlotColumns; ++x) {
        const LevelSpan &s = cols[static_cast<std::size_t>(x)];
        c.vline(kLeft + x, s.high ? high : low, s.low ? low : high, kDigital);
    }
}

// Scaled to the trace's own range within the window, labelled with it.
void draw_analog(Canvas &c, const std::vector<ValueSpan> &cols, int top) {
    double lo = cols.front().min, hi = cols.front().max;
    for (const ValueSpan &s : cols)
        lo = std::min(lo, s.min), hi = std::max(hi, s.max);
    if (hi - lo < 1e-9)
        lo -= 0.5, hi += 0.5;
    int y0 = top + 4, y1 = top + kAnalogLane - 6;
    auto y = [&](double v) { return y1 - static_cast<int>(std::lround((v - lo) / (hi - lo) * (y1 - y0))); };
    for (int x = 0; x < kPlotColumns; ++x)
        c.vline(kLeft + x, y(cols[static_cast<std::size_t>(x)].min), y(cols[static_cast<std::size_t>(x)].max), kAnalog);
    c.text(kLeft - 6 - Canvas::text_width(format("%.3gV", hi)), y0, format("%.3gV", hi), kRule);
    c.text(kLeft - 6 - Canvas::text_width(format("%.3gV", lo)), y1 - 6, format("%.3gV", lo), kRule);
}

// Ticks at multiples of the step, labelled in time from the run's start.
void draw_axis(Canvas &c, Window w, uint64_t tcy_ps, int top, int bottom) {
    double t0 = static_cast<double>(w.begin) * static_cast<double>(tcy_ps) * 1e-12;
    double seconds = static_cast<double>(w.end - w.begin) * static_cast<double>(tcy_ps) * 1e-12;
    double step = tick_step(seconds);
    bool ms = step >= 1e-3;
    c.hline(kLeft, kLeft + kPlotColumns - 1, bottom, kInk);
    for (auto k = static_cast<long long>(std::ceil(t0 / step - 1e-9)); k * step - t0 <= seconds * (1 + 1e-12); ++k) {
        int x = kLeft + static_cast<int>(std::lround((k * step - t0) / seconds * (kPlotColumns - 1)));
        c.vline(x, top, bottom - 1, kGrid);
        c.vline(x, bottom, bottom + 3, kInk);
        std::string label = format("%.10g", k * step * (ms ? 1e3 : 1e6));
        c.text(x - Canvas::text_width(label) / 2, bottom + 6, label, kInk);
    }
    c.text(kLeft + kPlotColumns - Canvas::text_width(ms ? "ms" : "us"), bottom + 18, ms ? "ms" : "us", kInk);
}

} // namespace

double tick_step(double seconds) {
    double decade = std::pow(10.0, std::floor(std::log10(seconds / 10)));
    for (;; decade *= 10)
        for (double m : {1.0, 2.0, 5.0})
            if (seconds / (decade * m) <= 10 * (1 + 1e-12))
                return decade * m;
}

PlotColumns::PlotColumns(const std::vector<PlotTrace> &traces, Window w) {
    for (const PlotTrace &t : traces) {
        Lane &l = lanes_.emplace_back(Lane{&t, std::nullopt, std::nullopt});
        if (t.digital)
            l.digital.emplace(t.digital->initial(), w, kPlotColumns);
        else
            l.analog.emplace(t.analog->samples().front().volts, w, kPlotColumns);
    }
}

void PlotColumns::take_before(uint64_t cycle) {
    auto wanted = [&](uint64_t c) { return c >= taken_ && c < cycle; };
    for (Lane &l : lanes_) {
        if (l.digital) {
            for (const pic18::Edge &e : l.trace->digital->edges())
                if (wanted(e.cycle))
                    l.digital->add(e);
        } else {
            for (const pic18::AnalogSample &s : l.trace->analog->samples())
                if (wanted(s.cycle))
                    l.analog->add(s);
        }
    }
    taken_ = std::max(taken_, cycle);
}

std::vector<PlotLane> PlotColumns::lanes() const {
    std::vector<PlotLane> out;
    for (const Lane &l : lanes_)
        out.push_back({l.trace->name, l.digital ? l.digital->columns() : std::vector<LevelSpan>{},
                       l.analog ? l.analog->columns() : std::vector<ValueSpan>{}});
    return out;
}

IndexedImage render_plot(const std::vector<PlotLane> &lanes, Window w, uint64_t tcy_ps, const std::string &title) {
    int height = 0;
    for (const PlotLane &l : lanes)
        height += lane_height(l);
    Canvas c(kLeft + kPlotColumns + kRight, kTitle + height + kAxis, kBackground);
    c.text(kLeft, 6, title, kInk);
    int bottom = kTitle + height;
    draw_axis(c, w, tcy_ps, kTitle, bottom);
    int top = kTitle;
    for (const PlotLane &l : lanes) {
        c.hline(kLeft, kLeft + kPlotColumns - 1, top, kRule);
        c.text(6, top + lane_height(l) / 2 - 3, l.name, kInk);
        if (l.values.empty())
            draw_digital(c, l.levels, top);
        else
            draw_analog(c, l.values, top);
        top += lane_height(l);
    }
    return c.image(kPalette);
}

} // namespace scope
