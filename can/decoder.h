// A receiver's view of a frame on the bus: it removes stuff bits, reads the
// fields as they arrive, and checks stuffing, the CRC and the fixed-form bits.
#pragma once

#include "can/frame.h"

#include <vector>

namespace can {

class Decoder {
public:
    enum class Step {
        None,
        StuffError,
        FormError,
        CrcError, // reported at the ACK delimiter: the flag follows it
        CrcDelim, // the CRC delimiter was fine: the ACK slot is next
        AckSlot,
        Valid, // the 6th EOF bit: the frame is valid for a receiver
        End,   // the 7th EOF bit: the frame is valid for its transmitter
    };

    // Begins a frame whose SOF (dominant) is the next bit pushed.
    void start();
    Step push(bool level);

    bool crc_ok() const { return crc_ok_; }
    Frame frame() const;

private:
    bool region_done() const { return region_end_ > 0 && static_cast<int>(bits_.size()) == region_end_; }
    Step stuffed_bit(bool level);
    Step fixed_bit(bool level);
    uint32_t value(int from, int width) const;

    std::vector<bool> bits_; // destuffed, SOF .. end of CRC
    int run_ = 0;
    bool last_ = true;
    int region_end_ = 0; // destuffed bits up to the end of the CRC, once DLC is known
    int post_ = -1;      // index past the CRC: delimiter, ACK slot, ACK delimiter, EOF 1..7
    bool crc_ok_ = false;
};

} // namespace can
