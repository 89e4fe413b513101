#include "can/candump.h"

#include <cstdio>

namespace can {

std::string candump_line(uint64_t when_ns, const Frame &f, const std::string &interface) {
    char stamp[40];
    std::snprintf(stamp, sizeof stamp, "(%010llu.%06llu) ", static_cast<unsigned long long>(when_ns / 1000000000),
                  static_cast<unsigned long long>(when_ns / 1000 % 1000000));
    return stamp + interface + " " + candump_text(f);
}

void CandumpWriter::write(uint64_t when_ns, const Frame &f) { out_ << candump_line(epoch_ + when_ns, f, if_) << '\n'; }

} // namespace can
