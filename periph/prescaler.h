// The prescaler in front of Timer0, Timer1 and Timer2 (their datasheet
// chapters): a counter of input clocks (Tcy, or external edges) that gives
// the timer one increment every `ratio` of them, the prescale value 1:ratio
// its control register selects.  Shared so the three timers count alike.
#pragma once

#include <cstdint>

namespace pic18 {

class Prescaler {
public:
    // Counts `clocks` more input clocks; returns the increments they complete.
    uint64_t count(uint64_t clocks) {
        uint64_t total = count_ + clocks;
        count_ = static_cast<uint32_t>(total % ratio_);
        return total / ratio_;
    }
    // The input clocks still missing to complete `increments` (at least 1) more.
    uint64_t clocks_to(uint64_t increments) const { return increments * ratio_ - count_; }
    // A new prescale value; the clocks counted so far are kept, wrapped to it.
    void set_ratio(uint32_t ratio) {
        ratio_ = ratio;
        count_ %= ratio_;
    }
    // A timer write clears the count (not the prescale value).
    void clear() { count_ = 0; }

private:
    uint32_t ratio_ = 1; // every timer resets with 1:1 (Timer0: PSA=1, bypassed)
    uint32_t count_ = 0; // input clocks counted towards the next increment
};

} // namespace pic18
