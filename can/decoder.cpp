#include "can/decoder.h"

namespace can {

void Decoder::start() {
    bits_.clear();
    run_ = 0;
    last_ = true;
    region_end_ = 0;
    post_ = -1;
    crc_ok_ = false;
}

Decoder::Step Decoder::push(bool level) { return post_ < 0 ? stuffed_bit(level) : fixed_bit(level); }

uint32_t Decoder::value(int from, int width) const {
    uint32_t v = 0;
    for (int i = from; i < from + width; ++i)
        v = (v << 1) | bits_[i];
    return v;
}

Decoder::Step Decoder::stuffed_bit(bool level) {
    if (run_ == 5) { // this must be a stuff bit, the complement of the run
        if (level == last_)
            return Step::StuffError;
        last_ = level;
        run_ = 1;
        if (region_done())
            post_ = 0;
        return Step::None;
    }
    run_ = level == last_ ? run_ + 1 : 1;
    last_ = level;
    bits_.push_back(level);
    int n = static_cast<int>(bits_.size());
    bool extended = n > 13 && bits_[13];
    int header = extended ? kExtHeaderBits : kStdHeaderBits;
    if (n == header) {
        bool remote = bits_[extended ? 32 : 12];
        uint32_t dlc = value(header - 4, 4);
        region_end_ = header + (remote ? 0 : 8 * static_cast<int>(dlc > 8 ? 8 : dlc)) + 15;
    }
    if (region_done()) {
        std::vector<bool> covered(bits_.begin(), bits_.end() - 15);
        crc_ok_ = crc15(covered) == value(region_end_ - 15, 15);
        if (run_ != 5)
            post_ = 0;
    }
    return Step::None;
}

// CRC delimiter, ACK slot, ACK delimiter, EOF: all recessive but the ACK slot.
// A dominant 7th EOF bit is an overload condition for a receiver, not an error
// (overload frames are not modelled).
Decoder::Step Decoder::fixed_bit(bool level) {
    int p = post_++;
    if (p == 0)
        return level ? Step::CrcDelim : Step::FormError;
    if (p == 1)
        return Step::AckSlot;
    if (p == 2) {
        if (!level)
            return Step::FormError;
        return crc_ok_ ? Step::None : Step::CrcError;
    }
    int eof = p - 3; // 0..6
    if (!level && eof < 6)
        return Step::FormError;
    if (eof == 5)
        return Step::Valid;
    return eof == 6 ? Step::End : Step::None;
}

Frame Decoder::frame() const {
    Frame f;
    f.extended = bits_[13];
    int header = f.extended ? kExtHeaderBits : kStdHeaderBits;
    f.id = f.extended ? (value(1, 11) << 18) | value(14, 18) : value(1, 11);
    f.remote = bits_[f.extended ? 32 : 12];
    uint32_t dlc = value(header - 4, 4);
    f.dlc = static_cast<uint8_t>(dlc > 8 ? 8 : dlc);
    if (!f.remote)
        for (int i = 0; i < f.dlc; ++i)
            f.data[i] = static_cast<uint8_t>(value(header + 8 * i, 8));
    return f;
}

} // namespace can
