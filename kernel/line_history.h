// The levels a line took over a stretch of time, so that a receiver sampling
// a frame at known cycles can read its samples when the frame ends instead
// of taking an event for each one.  A sample at cycle c sees the level just
// before c: a change at c itself is not seen, whichever is handled first.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace pic18 {

class LineHistory {
public:
    // A change of level at `cycle`, no earlier than the last one.
    void change(uint64_t cycle, bool level) { changes_.push_back({cycle, level}); }
    // Keep only what a sample at `cycle` or later can see.
    void forget_before(uint64_t cycle) {
        auto first = first_at_or_after(cycle);
        if (first != changes_.begin())
            base_ = first[-1].level;
        changes_.erase(changes_.begin(), first);
    }
    // The level a sample at `cycle` sees.
    bool before(uint64_t cycle) const {
        auto first = first_at_or_after(cycle);
        return first == changes_.begin() ? base_ : first[-1].level;
    }

private:
    struct Change {
        uint64_t cycle;
        bool level;
    };
    std::vector<Change>::const_iterator first_at_or_after(uint64_t cycle) const {
        return std::partition_point(changes_.begin(), changes_.end(),
                                    [cycle](const Change &c) { return c.cycle < cycle; });
    }

    bool base_ = false; // before the first change kept
    std::vector<Change> changes_;
};

} // namespace pic18
