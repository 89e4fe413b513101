#include "scope/raster.h"

#include <algorithm>
#include <stdexcept>

namespace scope {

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
