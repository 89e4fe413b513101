// What a CAN controller attached to the bus sees of it.  The PIC18F258 CAN
// module implements this; tests implement it with scripted nodes.  Times are
// bus time in nanoseconds.
#pragma once

#include "can/frame.h"

#include <cstdint>
#include <optional>

namespace can {

enum class ErrorType : uint8_t { Bit, Stuff, Crc, Form, Ack };

// Linux's reading of the counters: warning from 96, passive from 128,
// bus-off from 256 (TEC only).
enum class ErrorState : uint8_t { Active, Warning, Passive, BusOff };

struct Counters {
    int tec = 0;
    int rec = 0;
    ErrorState state = ErrorState::Active;
    bool operator==(const Counters &) const = default;
};

const char *name(ErrorType t);
const char *name(ErrorState s);

class Controller {
public:
    virtual ~Controller() = default;
    // Asked at each chance to start a frame: the frame to send next, if any,
    // as of `now` (in lock-step the MCU may have run past it).  The same frame
    // is offered again after a lost arbitration or an error.
    virtual std::optional<Frame> next_frame(uint64_t now) = 0;
    // Asked when the frame it offered is on the bus, won: whether the
    // controller may have another to send after it (true if unsure).  One
    // with nothing more is not asked again at the intermission's end; a
    // request made later comes through Bus::frame_ready as any other.
    virtual bool more_to_send() const { return true; }
    virtual void on_arbitration_lost(uint64_t /*when*/) {}
    virtual void on_error(uint64_t /*when*/, ErrorType /*type*/, bool /*transmitting*/) {}
    virtual void on_transmitted(uint64_t /*when*/, const Frame &) {}
    virtual void on_received(uint64_t /*when*/, const Frame &) {}
    virtual void on_state(uint64_t /*when*/, const Counters &) {}
    // Whether the node is off the bus's protocol at `when`: it drives no
    // dominant bit (no ACK, no error flag) and its counters stay as they are;
    // it still samples and decodes, so it can receive.
    virtual bool silent(uint64_t /*when*/) const { return false; }
};

} // namespace can
