#include "can/candump.h"
#include "can/frame.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace can;

namespace {
Frame std_frame(uint32_t id, std::vector<uint8_t> data) {
    Frame f;
    f.id = id;
    f.dlc = static_cast<uint8_t>(data.size());
    std::copy(data.begin(), data.end(), f.data.begin());
    return f;
}
} // namespace

// By hand: SOF 0, ID 001 0010 0011, RTR 0, IDE 0, r0 0, DLC 0100, data
// 11011110 10101101 10111110 11101111, CRC 100 1110 0110 1011 (0x4E6B).
// Runs of five: 0xBE's "11111" (stuff 0), then EF's "1111" + the CRC's first 1
// (stuff 0).  2 stuff bits: 44 + 32 + 2 = 78 bits, 81 with intermission.
TEST(CanFrame, HandComputedStuffBitsOfId123DeadBeef) {
    Frame f = std_frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF});
    EXPECT_EQ(crc15(header_and_data_bits(f)), 0x4E6B);
    EXPECT_EQ(stuff_bit_count(f), 2);
    EXPECT_EQ(frame_length_bits(f), 78);
    auto bits = frame_bits(f);
    // The first stuff bit follows 0xBE's five ones: SOF..DLC is 19 bits, then
    // DE AD (16), then "10" + "11111" of BE -> bit 19 + 16 + 7 = 42.
    ASSERT_TRUE(bits[42].stuff);
    EXPECT_EQ(bits[42].level, false);
    EXPECT_EQ(bits[42].field, Field::Data);
}

TEST(CanFrame, EightByteFramesAgainstTheFormula) {
    Frame f = std_frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF, 0xCA, 0xFE, 0xBA, 0xBE});
    EXPECT_EQ(stuff_bit_count(f), 5);
    EXPECT_EQ(frame_length_bits(f), 44 + 64 + 5);
    EXPECT_EQ(stuff_bit_count(std_frame(0x000, {0, 0, 0, 0, 0, 0, 0, 0})), 16);
    EXPECT_EQ(stuff_bit_count(std_frame(0x7FF, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF})), 15);
}

// §7.2's bound, 135 bits with intermission for 8 bytes, needs a stuff bit
// every 4 bits from SOF to the CRC's end, which the fixed IDE/r0/DLC bits
// forbid: the exhaustive search below finds no frame with 23, and this one
// has 22.
TEST(CanFrame, WorstCaseStandardFrame) {
    EXPECT_EQ(worst_case_bits_with_intermission(8, false), 135);
    EXPECT_EQ(worst_case_bits_with_intermission(0, false), 55);
    EXPECT_EQ(worst_case_bits_with_intermission(8, true), 160);
    Frame f = std_frame(0x000, {0x01, 0xE1, 0xE1, 0xE1, 0xE1, 0xE1, 0xE1, 0xE1});
    EXPECT_EQ(stuff_bit_count(f), 22);
    EXPECT_EQ(frame_length_bits(f) + kIntermissionBits, 133);
    EXPECT_LE(frame_length_bits(f) + kIntermissionBits, worst_case_bits_with_intermission(8, false));
}

namespace {
// Branch and bound over the 75 free bits (ID, data) of 8-byte standard data
// frames: from a run of k equal bits, r more bits hold at most
// (r - (5 - k)) / 4 + 1 stuff bits, CRC included.  Returns the most stuff
// bits any frame reaching `target` or more has, or less if none does.
struct StuffSearch {
    int target, best = 0;
    std::vector<bool> bits;
    static constexpr int kFree = 83; // SOF .. last data bit
    static int bound(int remaining, int run) {
        int need = 5 - run;
        return remaining < need ? 0 : (remaining - need) / 4 + 1;
    }
    static bool fixed(int pos, bool &level) {
        // SOF, RTR, IDE, r0 dominant; DLC = 1000
        static const std::pair<int, bool> f[] = {{0, false}, {12, false}, {13, false}, {14, false},
                                                 {15, true}, {16, false}, {17, false}, {18, false}};
        for (auto [p, l] : f)
            if (p == pos) {
                level = l;
                return true;
            }
        return false;
    }
    void leaf() {
        Frame f;
        for (int i = 0; i < 11; ++i)
            f.id = (f.id << 1) | bits[1 + i];
        f.dlc = 8;
        for (int i = 0; i < 64; ++i)
            f.data[i / 8] = static_cast<uint8_t>((f.data[i / 8] << 1) | bits[19 + i]);
        best = std::max(best, stuff_bit_count(f));
    }
    void dfs(int pos, int run, bool last, int stuffed) {
        if (stuffed + bound(kFree - pos + 15, run) < std::max(target, best + 1))
            return;
        if (pos == kFree) {
            leaf();
            return;
        }
        bool level;
        bool forced = fixed(pos, level);
        for (int option = 0; option < (forced ? 1 : 2); ++option) {
            bool b = forced ? level : (option == 0 ? last : !last);
            int r = b == last ? run + 1 : 1, s = stuffed;
            bool l = b;
            if (r == 5) {
                ++s;
                l = !b;
                r = 1;
            }
            bits.push_back(b);
            dfs(pos + 1, r, l, s);
            bits.pop_back();
        }
    }
};
} // namespace

// The 22 of WorstCaseStandardFrame is the maximum: no frame reaches 23.
TEST(CanFrame, NoEightByteStandardFrameHasMoreThan22StuffBits) {
    StuffSearch s{23};
    s.dfs(0, 0, true, 0);
    EXPECT_LT(s.best, 23);
    StuffSearch found{22}; // and the search does find the 22
    found.dfs(0, 0, true, 0);
    EXPECT_EQ(found.best, 22);
}

TEST(CanFrame, ExtendedAndRemoteLengths) {
    Frame e;
    e.id = 0x1F334455;
    e.extended = true;
    e.dlc = 8;
    e.data.fill(0x11);
    EXPECT_EQ(stuff_bit_count(e), 3);
    EXPECT_EQ(frame_length_bits(e), 64 + 64 + 3);
    Frame r;
    r.id = 0x123;
    r.remote = true;
    EXPECT_EQ(frame_length_bits(r), 44 + stuff_bit_count(r));
    EXPECT_EQ(stuff_bit_count(r), 1);
    r.dlc = 8; // a remote frame's DLC carries no data bits
    EXPECT_EQ(header_and_data_bits(r).size(), 19u);
}

// The shortest frame sets Bus::min_frame_latency_ns(): valid 43 bits after SOF.
TEST(CanFrame, ShortestFrame) {
    Frame r;
    r.id = 0x084;
    r.remote = true;
    r.dlc = 8;
    EXPECT_EQ(stuff_bit_count(r), 0);
    EXPECT_EQ(frame_length_bits(r) - 1, kMinDeliveryBits);
    Frame empty; // IDE, r0 and DLC 0000 after a dominant RTR: six dominant bits
    for (empty.id = 0; empty.id <= 0x7FF; ++empty.id)
        ASSERT_GE(stuff_bit_count(empty), 1);
}

TEST(CanFrame, ArbitrationFieldTags) {
    Frame s = std_frame(0x555, {});
    auto b = frame_bits(s); // 0x555 alternates: no stuff bits in the header
    EXPECT_EQ(b[0].field, Field::Sof);
    EXPECT_EQ(b[12].field, Field::Arbitration); // RTR
    EXPECT_EQ(b[13].field, Field::Arbitration); // IDE
    EXPECT_EQ(b[14].field, Field::Control);     // r0
}

TEST(CanFrame, RejectsOutOfRange) {
    Frame f;
    f.id = 0x800;
    EXPECT_THROW(validate(f), std::invalid_argument);
    f.extended = true;
    EXPECT_NO_THROW(validate(f));
    f.dlc = 9;
    EXPECT_THROW(validate(f), std::invalid_argument);
}

TEST(CanFrame, CandumpText) {
    EXPECT_EQ(candump_text(std_frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF})), "123#DEADBEEF");
    Frame e;
    e.id = 0x1F334455;
    e.extended = true;
    EXPECT_EQ(candump_text(e), "1F334455#");
    Frame r;
    r.id = 0x7;
    r.remote = true;
    EXPECT_EQ(candump_text(r), "007#R");
    r.dlc = 3;
    EXPECT_EQ(candump_text(r), "007#R3");
    EXPECT_EQ(candump_line(1234567890123ull, std_frame(0x1, {0x42})), "(0000001234.567890) can0 001#42");
}
