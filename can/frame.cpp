#include "can/frame.h"

#include <cstdio>
#include <stdexcept>

namespace can {

void validate(const Frame &f) {
    if (f.id > (f.extended ? 0x1FFFFFFFu : 0x7FFu))
        throw std::invalid_argument("CAN identifier out of range");
    if (f.dlc > 8)
        throw std::invalid_argument("CAN DLC above 8");
}

namespace {

template <class Bits> uint16_t crc_of(const Bits &bits) {
    uint16_t crc = 0;
    for (bool b : bits) {
        bool next = b ^ ((crc >> 14) & 1);
        crc = static_cast<uint16_t>((crc << 1) & 0x7FFF);
        if (next)
            crc ^= 0x4599;
    }
    return crc;
}

template <class Bits> void put(Bits &v, uint32_t value, int width) {
    for (int i = width - 1; i >= 0; --i)
        v.push_back((value >> i) & 1);
}

int data_bytes(const Frame &f) { return f.remote ? 0 : f.dlc; }

// SOF, arbitration, control and data fields into `v`.
template <class Bits> void put_header_and_data(const Frame &f, Bits &v) {
    validate(f);
    v.push_back(false); // SOF
    if (f.extended) {
        put(v, f.id >> 18, 11);
        v.push_back(true); // SRR
        v.push_back(true); // IDE
        put(v, f.id & 0x3FFFF, 18);
        v.push_back(f.remote);
        v.push_back(false); // r1
        v.push_back(false); // r0
    } else {
        put(v, f.id, 11);
        v.push_back(f.remote);
        v.push_back(false); // IDE
        v.push_back(false); // r0
    }
    put(v, f.dlc, 4);
    for (int i = 0; i < data_bytes(f); ++i)
        put(v, f.data[i], 8);
}

// The unstuffed bits up to the end of the CRC, in place: frame_bits runs
// once for every frame sent.
class RawBits {
public:
    void push_back(bool b) { bits_[size_++] = b; }
    const bool *begin() const { return bits_.data(); }
    const bool *end() const { return bits_.data() + size_; }
    int size() const { return size_; }
    bool operator[](int i) const { return bits_[static_cast<std::size_t>(i)]; }

private:
    std::array<bool, kExtHeaderBits + 64 + 15> bits_{};
    int size_ = 0;
};

// The tag of each unstuffed bit up to the end of the CRC sequence.
Field field_at(int pos, bool extended, int header) {
    if (pos == 0)
        return Field::Sof;
    int arbitration_end = extended ? 33 : 14; // exclusive: ext RTR is bit 32, IDE is bit 13
    if (pos < arbitration_end)
        return Field::Arbitration;
    return pos < header ? Field::Control : Field::Data;
}

} // namespace

uint16_t crc15(const std::vector<bool> &bits) { return crc_of(bits); }

std::vector<bool> header_and_data_bits(const Frame &f) {
    std::vector<bool> v;
    put_header_and_data(f, v);
    return v;
}

std::vector<Bit> frame_bits(const Frame &f) {
    RawBits raw;
    put_header_and_data(f, raw);
    int header = f.extended ? kExtHeaderBits : kStdHeaderBits;
    int data_end = raw.size();
    put(raw, crc_of(raw), 15);

    std::vector<Bit> out;
    out.reserve(static_cast<std::size_t>(raw.size() + raw.size() / 4 + 10)); // stuff bits, delimiters, ACK, EOF
    int run = 0;
    bool last = true;
    for (int pos = 0; pos < raw.size(); ++pos) {
        Field field = pos >= data_end ? Field::Crc : field_at(pos, f.extended, header);
        bool b = raw[pos];
        run = (b == last) ? run + 1 : 1;
        last = b;
        out.push_back({b, field, false});
        // Five equal bits: the complement follows, also after the CRC's last bit.
        if (run == 5) {
            last = !b;
            run = 1;
            out.push_back({last, field, true});
        }
    }
    out.push_back({true, Field::CrcDelim, false});
    out.push_back({true, Field::AckSlot, false});
    out.push_back({true, Field::AckDelim, false});
    for (int i = 0; i < 7; ++i)
        out.push_back({true, Field::Eof, false});
    return out;
}

int stuff_bit_count(const Frame &f) {
    int n = 0;
    for (const Bit &b : frame_bits(f))
        n += b.stuff;
    return n;
}

int frame_length_bits(const Frame &f) { return static_cast<int>(frame_bits(f).size()); }

int worst_case_bits_with_intermission(int dlc, bool extended, bool remote) {
    int n = remote ? 0 : dlc;
    int stuffed = (extended ? 54 : 34) + 8 * n; // SOF .. end of CRC
    return stuffed + (stuffed - 1) / 4 + 10 + kIntermissionBits;
}

std::string candump_text(const Frame &f) {
    char buf[48];
    int len = std::snprintf(buf, sizeof buf, f.extended ? "%08X#" : "%03X#", f.id);
    std::string s(buf, len);
    if (f.remote)
        return f.dlc ? s + "R" + std::to_string(f.dlc) : s + "R";
    for (int i = 0; i < f.dlc; ++i) {
        std::snprintf(buf, sizeof buf, "%02X", f.data[i]);
        s += buf;
    }
    return s;
}

} // namespace can
