#include "scope/raster.h"

#include "scope/font.h"

#include <algorithm>
#include <stdexcept>

namespace scope {

Canvas::Canvas(int width, int height, uint8_t background)
    : width_(width), height_(height),
      pixels_(static_cast<std::size_t>(std::max(width, 0)) * static_cast<std::size_t>(std::max(height, 0)),
              background) {
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("canvas: width and height must be positive");
}

std::size_t Canvas::index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
}

void Canvas::set(int x, int y, uint8_t colour) {
    if (x >= 0 && x < width_ && y >= 0 && y < height_)
        pixels_[index(x, y)] = colour;
}

void Canvas::hline(int x0, int x1, int y, uint8_t colour) {
    for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x)
        set(x, y, colour);
}

void Canvas::vline(int x, int y0, int y1, uint8_t colour) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
        set(x, y, colour);
}

int Canvas::text(int x, int y, std::string_view s, uint8_t colour) {
    for (char c : s) {
        const auto &rows = glyph(c);
        for (int r = 0; r < kGlyphHeight; ++r)
            for (int col = 0; col < kGlyphWidth; ++col)
                if (rows[static_cast<std::size_t>(r)] & (0x10 >> col))
                    set(x + col, y + r, colour);
        x += kGlyphWidth + 1;
    }
    return x;
}

int Canvas::text_width(std::string_view s) { return static_cast<int>(s.size()) * (kGlyphWidth + 1) - 1; }

IndexedImage Canvas::image(std::vector<std::array<uint8_t, 3>> palette) const {
    return IndexedImage{width_, height_, std::move(palette), pixels_};
}

namespace {

uint64_t column_start(int x, Window w, int columns) {
    auto n = static_cast<unsigned __int128>(w.end - w.begin);
    return w.begin + static_cast<uint64_t>(static_cast<unsigned __int128>(x) * n / static_cast<unsigned>(columns));
}

void check_columns(Window w, int columns) {
    if (columns <= 0 || w.end <= w.begin)
        throw std::invalid_argument("raster: columns must be positive and the window's begin before its end");
}

} // namespace

DigitalColumns::DigitalColumns(bool initial, Window w, int columns) : w_(w), columns_(columns), level_(initial) {
    check_columns(w, columns);
    out_.resize(static_cast<std::size_t>(columns));
}

// An edge at a column's first cycle sets the level it starts with; one
// inside it shows its level there.
void DigitalColumns::add(const pic18::Edge &e) {
    for (auto n = static_cast<std::size_t>(columns_); x_ < n; ++x_, started_ = false) {
        if (!started_) {
            if (e.cycle <= column_start(static_cast<int>(x_), w_, columns_)) {
                level_ = e.level;
                return;
            }
            mark();
            started_ = true;
        }
        if (e.cycle < column_start(static_cast<int>(x_) + 1, w_, columns_)) {
            level_ = e.level;
            mark();
            return;
        }
    }
}

std::vector<LevelSpan> DigitalColumns::columns() const {
    DigitalColumns rest = *this;
    for (auto n = static_cast<std::size_t>(columns_); rest.x_ < n; ++rest.x_, rest.started_ = false)
        if (!rest.started_)
            rest.mark();
    return rest.out_;
}

AnalogColumns::AnalogColumns(double first, Window w, int columns) : w_(w), columns_(columns), held_(first) {
    check_columns(w, columns);
    out_.resize(static_cast<std::size_t>(columns));
}

void AnalogColumns::open() {
    begun_ = true;
    span_ = {held_, held_};
}

// The value held at the window's begin is the last sample at or before it.
void AnalogColumns::add(const pic18::AnalogSample &s) {
    if (!begun_) {
        if (s.cycle <= w_.begin) {
            held_ = s.volts;
            return;
        }
        open();
    }
    auto n = static_cast<std::size_t>(columns_);
    for (; x_ < n && s.cycle >= column_start(static_cast<int>(x_) + 1, w_, columns_); ++x_) {
        out_[x_] = span_;
        span_ = {held_, held_};
    }
    if (x_ == n)
        return;
    held_ = s.volts;
    span_.min = std::min(span_.min, held_);
    span_.max = std::max(span_.max, held_);
}

std::vector<ValueSpan> AnalogColumns::columns() const {
    AnalogColumns rest = *this;
    if (!rest.begun_)
        rest.open();
    for (auto n = static_cast<std::size_t>(columns_); rest.x_ < n; ++rest.x_) {
        rest.out_[rest.x_] = rest.span_;
        rest.span_ = {rest.held_, rest.held_};
    }
    return rest.out_;
}

std::vector<LevelSpan> digital_columns(bool initial, const std::vector<pic18::Edge> &edges, Window w, int columns) {
    DigitalColumns c(initial, w, columns);
    for (const pic18::Edge &e : edges)
        c.add(e);
    return c.columns();
}

std::vector<ValueSpan> analog_columns(const std::vector<pic18::AnalogSample> &samples, Window w, int columns) {
    if (samples.empty())
        throw std::invalid_argument("raster: an analog trace needs at least its first sample");
    AnalogColumns c(samples.front().volts, w, columns);
    for (const pic18::AnalogSample &s : samples)
        c.add(s);
    return c.columns();
}

} // namespace scope
