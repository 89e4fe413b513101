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

std::vector<LevelSpan> digital_columns(bool initial, const std::vector<pic18::Edge> &edges, Window w, int columns) {
    check_columns(w, columns);
    std::vector<LevelSpan> out(static_cast<std::size_t>(columns));
    bool level = initial;
    std::size_t e = 0;
    for (int x = 0; x < columns; ++x) {
        LevelSpan &s = out[static_cast<std::size_t>(x)];
        // An edge at the column's first cycle sets the level it starts with.
        for (uint64_t start = column_start(x, w, columns); e < edges.size() && edges[e].cycle <= start; ++e)
            level = edges[e].level;
        (level ? s.high : s.low) = true;
        uint64_t next = column_start(x + 1, w, columns);
        for (; e < edges.size() && edges[e].cycle < next; ++e) {
            level = edges[e].level;
            (level ? s.high : s.low) = true;
        }
    }
    return out;
}

std::vector<ValueSpan> analog_columns(const std::vector<pic18::AnalogSample> &samples, Window w, int columns) {
    check_columns(w, columns);
    if (samples.empty())
        throw std::invalid_argument("raster: an analog trace needs at least its first sample");
    std::vector<ValueSpan> out(static_cast<std::size_t>(columns));
    double held = samples.front().volts;
    std::size_t i = 0;
    // The value held at the window's begin is the last sample at or before it.
    for (; i < samples.size() && samples[i].cycle <= w.begin; ++i)
        held = samples[i].volts;
    for (int x = 0; x < columns; ++x) {
        uint64_t next = column_start(x + 1, w, columns);
        ValueSpan s{held, held};
        for (; i < samples.size() && samples[i].cycle < next; ++i) {
            held = samples[i].volts;
            s.min = std::min(s.min, held);
            s.max = std::max(s.max, held);
        }
        out[static_cast<std::size_t>(x)] = s;
    }
    return out;
}

} // namespace scope
