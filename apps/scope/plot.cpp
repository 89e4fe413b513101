#include "scope/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace scope {

namespace {

constexpr Rgb kBackground{255, 255, 255}, kGrid{225, 225, 225}, kRule{150, 150, 150};
constexpr int kRight = 16, kAxis = 30;

using Context = cairo_t;

int lane_height(const PlotLane &l) { return l.values.empty() ? kDigitalLane : kAnalogLane; }

void colour(Context *cr, Rgb c) { cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0); }

// DejaVu Sans (fonts-dejavu-core), anti-aliased in grey, with the hinting
// fixed here rather than left to the host's fontconfig, so that the bytes
// depend on the inputs alone.
void font(Context *cr, double size) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_font_options_t *o = cairo_font_options_create();
    cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_SLIGHT);
    cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_ON);
    cairo_set_font_options(cr, o);
    cairo_font_options_destroy(o);
}

enum class Align { Left, Centre, Right };

// Text with its baseline at y, starting, centred or ending at x.
void text(Context *cr, double x, double y, const std::string &s, Align align) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    double shift = align == Align::Left ? 0 : align == Align::Centre ? e.x_advance / 2 : e.x_advance;
    cairo_move_to(cr, std::round(x - shift), y);
    cairo_show_text(cr, s.c_str());
}

// Lines one pixel wide on the pixel grid, so they stay sharp.
void hline(Context *cr, int x0, int x1, int y) {
    cairo_rectangle(cr, x0, y, x1 - x0 + 1, 1);
    cairo_fill(cr);
}

void vline(Context *cr, int x, int y0, int y1) {
    cairo_rectangle(cr, x, std::min(y0, y1), 1, std::abs(y1 - y0) + 1);
    cairo_fill(cr);
}

// Each column two pixels thick at the levels it shows, and across between
// them where it shows both, so a pulse shorter than a column still shows;
// an edge on a column's first cycle puts the riser in that column.
void draw_digital(Context *cr, const std::vector<LevelSpan> &cols, int top) {
    int high = top + 5, low = top + kDigitalLane - 7;
    colour(cr, kDigitalInk);
    for (std::size_t x = 0; x < cols.size(); ++x) {
        LevelSpan s = cols[x];
        if (x > 0 && cols[x - 1].high != cols[x - 1].low && s.high != s.low && cols[x - 1].high != s.high)
            s.high = s.low = true;
        vline(cr, kPlotLeft + static_cast<int>(x), (s.high ? high : low) - 1, s.low ? low : high);
    }
}

// Scaled to the trace's own range within the window and labelled with it;
// the line runs through each column's minimum and maximum, so a current
// bump shows at any zoom.
void draw_analog(Context *cr, const std::vector<ValueSpan> &cols, int top) {
    double lo = cols.front().min, hi = cols.front().max;
    for (const ValueSpan &s : cols)
        lo = std::min(lo, s.min), hi = std::max(hi, s.max);
    if (hi - lo < 1e-9)
        lo -= 0.5, hi += 0.5;
    double y0 = top + 4.5, y1 = top + kAnalogLane - 5.5;
    auto y = [&](double v) { return y1 - (v - lo) / (hi - lo) * (y1 - y0); };
    double last = y(cols.front().min);
    cairo_move_to(cr, kPlotLeft + 0.5, last);
    for (int x = 0; x < kPlotColumns; ++x) {
        double a = y(cols[static_cast<std::size_t>(x)].min), b = y(cols[static_cast<std::size_t>(x)].max);
        if (std::abs(last - b) < std::abs(last - a))
            std::swap(a, b);
        cairo_line_to(cr, kPlotLeft + x + 0.5, a);
        cairo_line_to(cr, kPlotLeft + x + 0.5, b);
        last = b;
    }
    colour(cr, kAnalogInk);
    cairo_set_line_width(cr, 1.5);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
    colour(cr, kRule);
    font(cr, 10);
    text(cr, kPlotLeft - 6, top + 13, fmt::format("{:.3g} V", hi), Align::Right);
    text(cr, kPlotLeft - 6, top + kAnalogLane - 5, fmt::format("{:.3g} V", lo), Align::Right);
}

// Ticks at multiples of the step, labelled in time from the run's start.
void draw_axis(Context *cr, Window w, uint64_t tcy_ps, int top, int bottom) {
    double t0 = static_cast<double>(w.begin) * static_cast<double>(tcy_ps) * 1e-12;
    double seconds = static_cast<double>(w.end - w.begin) * static_cast<double>(tcy_ps) * 1e-12;
    double step = tick_step(seconds);
    bool ms = step >= 1e-3;
    font(cr, 10);
    for (auto k = static_cast<long long>(std::ceil(t0 / step - 1e-9)); k * step - t0 <= seconds * (1 + 1e-12); ++k) {
        int x = kPlotLeft + static_cast<int>(std::lround((k * step - t0) / seconds * (kPlotColumns - 1)));
        colour(cr, kGrid);
        vline(cr, x, top, bottom - 1);
        colour(cr, kInk);
        vline(cr, x, bottom, bottom + 3);
        text(cr, x + 0.5, bottom + 15, fmt::format("{:.10g}", k * step * (ms ? 1e3 : 1e6)), Align::Centre);
    }
    hline(cr, kPlotLeft, kPlotLeft + kPlotColumns - 1, bottom);
    text(cr, kPlotLeft + kPlotColumns, bottom + 27, ms ? "ms" : "us", Align::Right);
}

void draw_lane(Context *cr, const PlotLane &l, int top) {
    colour(cr, kRule);
    hline(cr, kPlotLeft, kPlotLeft + kPlotColumns - 1, top);
    colour(cr, kInk);
    font(cr, 11);
    text(cr, 6, top + lane_height(l) / 2 + 4, l.name, Align::Left);
    if (l.values.empty())
        draw_digital(cr, l.levels, top);
    else
        draw_analog(cr, l.values, top);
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

Picture render_plot(const std::vector<PlotLane> &lanes, Window w, uint64_t tcy_ps, const std::string &title) {
    int height = 0;
    for (const PlotLane &l : lanes)
        height += lane_height(l);
    Picture picture(kPlotLeft + kPlotColumns + kRight, kPlotTop + height + kAxis);
    auto cr = picture.draw();
    colour(cr.get(), kBackground);
    cairo_paint(cr.get());
    colour(cr.get(), kInk);
    font(cr.get(), 12);
    text(cr.get(), kPlotLeft, 15, title, Align::Left);
    int bottom = kPlotTop + height;
    draw_axis(cr.get(), w, tcy_ps, kPlotTop, bottom);
    int top = kPlotTop;
    for (const PlotLane &l : lanes) {
        draw_lane(cr.get(), l, top);
        top += lane_height(l);
    }
    return picture;
}

} // namespace scope
