#include "kernel/analog.h"

namespace pic18 {

void AnalogNet::drive(uint64_t cycle, Drive d) {
    previous_ = std::move(current_);
    current_ = std::move(d);
    for (const Listener &l : listeners_)
        l(cycle);
}

} // namespace pic18
