#include "can/confinement.h"

#include <algorithm>

namespace can {

const char *name(ErrorType t) {
    switch (t) {
    case ErrorType::Bit: return "bit";
    case ErrorType::Stuff: return "stuff";
    case ErrorType::Crc: return "crc";
    case ErrorType::Form: return "form";
    case ErrorType::Ack: return "ack";
    }
    return "?";
}

const char *name(ErrorState s) {
    switch (s) {
    case ErrorState::Active: return "error-active";
    case ErrorState::Warning: return "error-warning";
    case ErrorState::Passive: return "error-passive";
    case ErrorState::BusOff: return "bus-off";
    }
    return "?";
}

// A bus-off node leaves that state only through recover_from_bus_off().
bool ErrorCounters::update() {
    ErrorState old = c_.state;
    if (old == ErrorState::BusOff)
        return false;
    if (c_.tec >= 256)
        c_.state = ErrorState::BusOff;
    else if (c_.tec >= 128 || c_.rec >= 128)
        c_.state = ErrorState::Passive;
    else if (c_.tec >= 96 || c_.rec >= 96)
        c_.state = ErrorState::Warning;
    else
        c_.state = ErrorState::Active;
    return c_.state != old;
}

bool ErrorCounters::transmit_error() {
    c_.tec += 8;
    return update();
}

// REC keeps counting above 255 on a real controller only as "passive"; it
// cannot cause bus-off, so it is held at 255 like TEC's register width.
bool ErrorCounters::receive_error() {
    c_.rec = std::min(c_.rec + 1, 255);
    return update();
}

bool ErrorCounters::receive_error_severe() {
    c_.rec = std::min(c_.rec + 8, 255);
    return update();
}

bool ErrorCounters::transmit_success() {
    c_.tec = std::max(c_.tec - 1, 0);
    return update();
}

bool ErrorCounters::receive_success() {
    c_.rec = c_.rec > 127 ? 127 : std::max(c_.rec - 1, 0);
    return update();
}

bool ErrorCounters::recover_from_bus_off() {
    c_ = Counters{};
    return true;
}

} // namespace can
