// A bus log in candump's format, `(seconds.micros) can0 123#DEADBEEF`, with
// simulated time: can-utils (canplayer, log2asc) and python-can read it.
#pragma once

#include "can/frame.h"

#include <cstdint>
#include <ostream>
#include <string>

namespace can {

class CandumpWriter {
public:
    // `epoch_ns` is added to every time: log2asc (can-utils 2020.11) takes
    // a first timestamp under one second for "no start time yet" and writes
    // a header before each such frame, so give logs for it an epoch.
    explicit CandumpWriter(std::ostream &out, std::string interface = "can0", uint64_t epoch_ns = 0)
        : out_(out), if_(std::move(interface)), epoch_(epoch_ns) {}
    // Time in nanoseconds, written as seconds and whole microseconds.
    void write(uint64_t when_ns, const Frame &f);

private:
    std::ostream &out_;
    std::string if_;
    uint64_t epoch_;
};

std::string candump_line(uint64_t when_ns, const Frame &f, const std::string &interface = "can0");

} // namespace can
