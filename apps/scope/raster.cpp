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
