#include "kernel/pin.h"

namespace pic18 {

void Pin::drive_output(uint64_t cycle, bool enabled, bool latch) {
    output_ = enabled;
    latch_ = latch;
    resolve(cycle);
}

void Pin::drive_external(uint64_t cycle, std::optional<bool> level) {
    external_ = level;
    resolve(cycle);
}

void Pin::drive_peripheral(uint64_t cycle, std::optional<bool> level) {
    peripheral_ = level;
    resolve(cycle);
}

void Pin::resolve(uint64_t cycle) {
    bool level = peripheral_ ? *peripheral_ : output_ ? latch_ : external_.value_or(false);
    if (level == level_)
        return;
    level_ = level;
    for (const Listener &l : listeners_)
        l(cycle, level);
}

} // namespace pic18
