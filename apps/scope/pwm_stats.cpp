#include "scope/pwm_stats.h"

#include <algorithm>

namespace scope {

namespace {

class Accumulator {
public:
    void add(uint64_t v) {
        s_.min = s_.count ? std::min(s_.min, v) : v;
        s_.max = s_.count ? std::max(s_.max, v) : v;
        ++s_.count;
        sum_ += static_cast<double>(v);
    }
    Spread result() const {
        Spread s = s_;
        s.mean = s.count ? sum_ / static_cast<double>(s.count) : 0;
        return s;
    }

private:
    Spread s_;
    double sum_ = 0;
};

} // namespace

PwmStats pwm_stats(bool initial, const std::vector<pic18::Edge> &edges) {
    Accumulator period, width;
    bool level = initial, seen_rise = false;
    uint64_t rise = 0;
    for (const pic18::Edge &e : edges) {
        if (e.level == level)
            continue;
        level = e.level;
        if (level) {
            if (seen_rise)
                period.add(e.cycle - rise);
            rise = e.cycle;
            seen_rise = true;
        } else if (seen_rise) {
            width.add(e.cycle - rise);
        }
    }
    return {period.result(), width.result()};
}

} // namespace scope
