// A classic CAN frame (ISO 11898-1 / Bosch 2.0 A and B) and its bit stream:
// the fields from SOF to EOF, the CRC-15 and the stuff bits, so that a
// frame's duration on the bus follows from its content.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace can {

struct Frame {
    uint32_t id = 0;       // 11 bits, or 29 if extended
    bool extended = false; // IDE
    bool remote = false;   // RTR: no data field
    uint8_t dlc = 0;       // 0..8
    std::array<uint8_t, 8> data{};

    bool operator==(const Frame &) const = default;
};

// Throws std::invalid_argument for an identifier or DLC out of range.
void validate(const Frame &f);

// Where a bit lies in a frame; the transmitter's rules depend on it.
enum class Field : uint8_t { Sof, Arbitration, Control, Data, Crc, CrcDelim, AckSlot, AckDelim, Eof };

struct Bit {
    bool level; // true = recessive (1), false = dominant (0)
    Field field;
    bool stuff; // a stuff bit the transmitter inserted
};

// CRC-15 (polynomial 0x4599, initial value 0) over the given bits.
uint16_t crc15(const std::vector<bool> &bits);

// SOF, arbitration, control and data fields, unstuffed.
std::vector<bool> header_and_data_bits(const Frame &f);

// The whole frame as the transmitter sends it, SOF to the last EOF bit, with
// stuff bits; the ACK slot is sent recessive.
std::vector<Bit> frame_bits(const Frame &f);

// Stuff bits the frame carries (counted over SOF .. end of the CRC sequence).
int stuff_bit_count(const Frame &f);

// Bits on the bus from SOF to the end of EOF, and with the 3-bit intermission.
int frame_length_bits(const Frame &f);
inline constexpr int kIntermissionBits = 3;

// Upper bound for any frame of this kind (one stuff bit per 4 bits after the
// first, Linux can/length.h): 135 bits incl. intermission for 8 standard bytes.
int worst_case_bits_with_intermission(int dlc, bool extended, bool remote = false);

// The shortest time from a frame's SOF to its receivers' valid instant (the
// 6th EOF bit): 43 bits, for a 44-bit standard remote frame without stuff bits
// (0x084 with DLC 8 is one; a data frame with DLC 0 always has a stuff bit).
inline constexpr int kMinDeliveryBits = 43;

// Bit positions after SOF that the standard and extended headers end at.
inline constexpr int kStdHeaderBits = 19; // SOF, 11 ID, RTR, IDE, r0, DLC 4
inline constexpr int kExtHeaderBits = 39; // SOF, 11 ID, SRR, IDE, 18 ID, RTR, r1, r0, DLC 4

// candump's frame text: 123#DEADBEEF, 1F334455#..., 123#R (remote, DLC 0), 123#R3.
std::string candump_text(const Frame &f);

} // namespace can
