// Timing claims: frame durations from content, arbitration instants, the
// error-confinement sequence to bus-off and the recovery instant.
#include "test_node.h"

#include <gtest/gtest.h>

using namespace can_test;

namespace {
constexpr uint64_t kBit = 1000; // 1 Mbit/s
// A frame requested at 0 starts at the boundary after the node's first
// sample point (875 ns): SOF occupies [1000, 2000).
constexpr uint64_t kSof = 1000;
} // namespace

TEST(CanTiming, EightByteFrameArrivesAfterItsBitCount) {
    for (bool fast : {true, false}) {
        Bus bus(kBit);
        bus.set_fast_path(fast);
        TestNode a, b;
        bus.attach(a);
        bus.attach(b);
        Frame f = frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF, 0xCA, 0xFE, 0xBA, 0xBE});
        const uint64_t bits = 44 + 64 + 5; // 5 stuff bits (CanFrame.EightByteFramesAgainstTheFormula)
        send(bus, 0, a, f, 0);
        send(bus, 0, a, frame(0x124, {}), 0);
        bus.advance_to(1000000);
        ASSERT_EQ(b.received.size(), 2u);
        // Receivers: valid at the end of the 6th EOF bit; the transmitter at the 7th.
        EXPECT_EQ(b.received[0].first, kSof + (bits - 1) * kBit);
        EXPECT_EQ(a.transmitted[0].first, kSof + bits * kBit);
        // The next frame follows the 3-bit intermission.
        uint64_t sof2 = kSof + (bits + 3) * kBit;
        Frame g = frame(0x124, {});
        EXPECT_EQ(a.transmitted[1].first, sof2 + frame_length_bits(g) * kBit);
        EXPECT_EQ(b.received[0].second, f);
        EXPECT_EQ(bus.stats().frames_at_once, fast ? 2u : 0u);
    }
}

TEST(CanTiming, WorstCaseFrameTakesItsStuffBits) {
    Bus bus(kBit);
    TestNode a, b;
    bus.attach(a);
    bus.attach(b);
    send(bus, 0, a, frame(0x000, {0x01, 0xE1, 0xE1, 0xE1, 0xE1, 0xE1, 0xE1, 0xE1}), 0);
    bus.advance_to(1000000);
    ASSERT_EQ(a.transmitted.size(), 1u);
    EXPECT_EQ(a.transmitted[0].first, kSof + 130 * kBit); // 44 + 64 + 22 stuff bits
}

TEST(CanTiming, LowerIdentifierWinsAndTheLoserRetriesAfter) {
    for (bool fast : {true, false}) {
        Bus bus(kBit);
        bus.set_fast_path(fast);
        TestNode a, b, c;
        bus.attach(a);
        bus.attach(b);
        bus.attach(c);
        Frame fa = frame(0x200, {1}), fb = frame(0x100, {2});
        send(bus, 0, a, fa, 0);
        send(bus, 1, b, fb, 0);
        bus.advance_to(1000000);
        // 0x200 = 010 0000 0000 and 0x100 = 001 0000 0000 part at the second
        // ID bit, bit 2 after SOF: a learns it at that bit's end.
        ASSERT_EQ(a.lost.size(), 1u);
        EXPECT_EQ(a.lost[0], kSof + 3 * kBit);
        ASSERT_EQ(b.transmitted.size(), 1u);
        uint64_t b_len = frame_length_bits(fb);
        EXPECT_EQ(b.transmitted[0].first, kSof + b_len * kBit);
        uint64_t a_sof = kSof + (b_len + 3) * kBit;
        ASSERT_EQ(a.transmitted.size(), 1u);
        EXPECT_EQ(a.transmitted[0].first, a_sof + frame_length_bits(fa) * kBit);
        ASSERT_EQ(c.received.size(), 2u);
        EXPECT_EQ(c.received[0].second, fb);
        EXPECT_EQ(c.received[1].second, fa);
        EXPECT_EQ(a.received.size(), 1u); // the loser received the winner's frame
    }
}

TEST(CanTiming, StandardBeatsExtendedAndDataBeatsRemote) {
    auto winner = [](Frame x, Frame y) {
        Bus bus(kBit);
        TestNode a, b, c;
        bus.attach(a);
        bus.attach(b);
        bus.attach(c);
        send(bus, 0, a, x, 0);
        send(bus, 1, b, y, 0);
        bus.advance_to(1000000);
        return c.received.at(0).second;
    };
    Frame std_f = frame(0x123, {});
    Frame ext_f = frame(0x123u << 18, {}, true); // same 11-bit base
    EXPECT_EQ(winner(ext_f, std_f), std_f);
    EXPECT_EQ(winner(std_f, ext_f), std_f);
    Frame remote = frame(0x123, {});
    remote.remote = true;
    EXPECT_EQ(winner(remote, std_f), std_f);
    Frame ext_remote = ext_f;
    ext_remote.remote = true;
    EXPECT_EQ(winner(ext_remote, ext_f), ext_f);
}

TEST(CanTiming, LoneTransmitterBecomesErrorPassiveAndStaysAt128) {
    Bus bus(kBit);
    TestNode a;
    bus.attach(a);
    Frame f = frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF});
    send(bus, 0, a, f, 0);
    const uint64_t ack = 34 + 32 + 2 + 1; // the ACK slot's bit index after SOF
    bus.advance_to(2000000);
    // Error-active: ACK error at the ACK slot, flag 6 + delimiter 8 +
    // intermission 3, so each attempt takes ack + 18 bits.
    ASSERT_GE(a.errors.size(), 16u);
    EXPECT_EQ(a.errors[0].first, kSof + (ack + 1) * kBit);
    EXPECT_EQ(a.errors[1].first, kSof + (ack + 18 + ack + 1) * kBit);
    ASSERT_EQ(a.states.size(), 2u);
    EXPECT_EQ(a.states[0].second, (Counters{96, 0, ErrorState::Warning}));
    EXPECT_EQ(a.states[1].second, (Counters{128, 0, ErrorState::Passive}));
    EXPECT_EQ(a.states[1].first, kSof + (15 * (ack + 18) + ack + 1) * kBit);
    bus.advance_to(20000000);
    // The 16th error at kSof + (15 x 87 + 70) bits = 1.376 ms, then one every
    // 95 bits: 196 more by 1.376 + 196 x 0.095 = 19.996 ms, 212 in all.
    EXPECT_EQ(a.errors.size(), 212u);
    EXPECT_EQ(bus.counters(0), (Counters{128, 0, ErrorState::Passive}));
    EXPECT_EQ(a.states.size(), 2u);
    // Error-passive attempts add the 8-bit suspend transmission.
    uint64_t passive_gap = a.errors[20].first - a.errors[19].first;
    EXPECT_EQ(passive_gap, (ack + 18 + 8) * kBit);
}

// A flip seen by every node turns a recessive stuff bit in the data field
// dominant: the transmitter reads a bit error, the receiver a stuff error, at
// the same bit.  32 of them take the transmitter (node 0) to bus-off (TEC
// 256).  Returns the bus-off instant: the bit after the 32nd flipped one.
static uint64_t flip_to_bus_off(Bus &bus, const Frame &f) {
    auto bits = frame_bits(f);
    uint64_t s = 0;
    while (!(bits[s].stuff && bits[s].field == Field::Data))
        ++s;
    uint64_t sof = kSof, off = 0;
    for (int k = 1; k <= 32; ++k) {
        bus.add_fault(BitFlipAt{sof + s * kBit});
        off = sof + (s + 1) * kBit;
        sof += (s + (k >= 16 ? 26 : 18)) * kBit; // passive from the 16th: + suspend
    }
    return off;
}

// Nodes a and b, a sending f into flip_to_bus_off's flips: bus-off at `off`.
struct BusOffPair {
    Bus bus{kBit};
    TestNode a, b;
    Frame f = frame(0x555, {0x00});
    uint64_t off = 0;
    BusOffPair() {
        bus.attach(a);
        bus.attach(b);
        off = flip_to_bus_off(bus, f);
        send(bus, 0, a, f, 0);
    }
};

TEST(CanTiming, BitErrorsToBusOffAndRecoveryAfter128x11RecessiveBits) {
    BusOffPair p;
    auto &[bus, a, b, f, expected_off] = p;
    bus.advance_to(10000000);
    ASSERT_EQ(a.states.size(), 4u);
    EXPECT_EQ(a.states[0].second.state, ErrorState::Warning);
    EXPECT_EQ(a.states[1].second.state, ErrorState::Passive);
    EXPECT_EQ(a.states[2].second, (Counters{256, 0, ErrorState::BusOff}));
    EXPECT_EQ(a.states[3].second, (Counters{0, 0, ErrorState::Active}));
    uint64_t off = a.states[2].first;
    EXPECT_EQ(off, expected_off);
    // b's active flag fills the 6 bits after; then 128 x 11 recessive bits.
    EXPECT_EQ(a.states[3].first, off + (6 + 128 * 11) * kBit);
    EXPECT_EQ(b.errors.size(), 32u);
    EXPECT_EQ(b.errors[0].second, ErrorType::Stuff);
    EXPECT_EQ(a.errors[0].second, ErrorType::Bit);
    // Recovered, a sends its frame.
    ASSERT_EQ(b.received.size(), 1u);
    EXPECT_EQ(b.received[0].second, f);
}

// The same recovery with the bus run in lock-step windows, as a System runs
// it: the idle bus skips each window's time lazily, and the skips must add up
// to the 128 x 11 recessive bits exactly.  437 ns windows, on no bit's grid.
TEST(CanTiming, BusOffRecoveryInstantIsTheSameInShortWindows) {
    BusOffPair p;
    auto &[bus, a, b, f, off] = p;
    for (uint64_t t = 0; t < 10000000; t += 437) {
        ASSERT_GE(bus.next_event_time(), bus.now());
        bus.advance_to(t);
    }
    ASSERT_EQ(a.states.size(), 4u);
    EXPECT_EQ(a.states[2], std::make_pair(off, Counters{256, 0, ErrorState::BusOff}));
    EXPECT_EQ(a.states[3], std::make_pair(off + (6 + 128 * 11) * kBit, Counters{0, 0, ErrorState::Active}));
    ASSERT_EQ(b.received.size(), 1u);
    EXPECT_GT(b.received[0].first, a.states[3].first);
}

// A node disconnected and reconnected while bus-off stays bus-off: it sends
// nothing until its 128 x 11 recessive bits, which go on counting while it
// is off the wire (it reads its own recessive level) and after.
TEST(CanTiming, ReconnectingDuringBusOffDoesNotEndIt) {
    BusOffPair p;
    auto &[bus, a, b, f, off] = p;
    bus.add_fault(Disconnect{0, off + 100 * kBit, off + 200 * kBit});
    bus.advance_to(10000000);
    ASSERT_EQ(a.states.size(), 4u);
    EXPECT_EQ(a.states[2], std::make_pair(off, Counters{256, 0, ErrorState::BusOff}));
    EXPECT_EQ(a.states[3], std::make_pair(off + (6 + 128 * 11) * kBit, Counters{0, 0, ErrorState::Active}));
    ASSERT_EQ(b.received.size(), 1u) << "nothing sent in bus-off";
    EXPECT_GT(b.received[0].first, a.states[3].first);
}

// Rule 12 counts occurrences of 11 recessive bits, not time: with b sending
// back to back (c acknowledging) while a is bus-off, the only such runs are
// the gaps between frames.  0x100 with 01 is 55 bits, no recessive run
// longer than 3 before the CRC delimiter and the ACK slot dominant, so each
// frame gives one run: its ACK delimiter, 7 EOF bits and 3 intermission
// bits, 58 bits apart.  The first run is b's delimiter and intermission
// after its flag (off + 6 .. off + 17 bits), b's first SOF right after it;
// the 128th ends with the 127th frame's intermission: a is back at off +
// (17 + 127 x 58) bits.
TEST(CanTiming, BusOffRecoveryCountsRunsOfElevenRecessiveBitsNotTime) {
    Bus bus(kBit);
    TestNode a, b, c;
    bus.attach(a);
    bus.attach(b);
    bus.attach(c);
    Frame f = frame(0x555, {0x00});
    uint64_t off = flip_to_bus_off(bus, f);
    send(bus, 0, a, f, 0);
    const Frame traffic = frame(0x100, {1});
    ASSERT_EQ(frame_length_bits(traffic), 55);
    for (int k = 0; k < 140; ++k)
        send(bus, 1, b, traffic, off);
    bus.advance_to(20000000);
    ASSERT_EQ(a.states.size(), 4u);
    EXPECT_EQ(a.states[2], std::make_pair(off, Counters{256, 0, ErrorState::BusOff}));
    EXPECT_EQ(a.states[3], std::make_pair(off + (17 + 127 * 58) * kBit, Counters{0, 0, ErrorState::Active}));
    ASSERT_GE(b.transmitted.size(), 127u);
    EXPECT_EQ(b.transmitted[0].first, off + (17 + 55) * kBit);
}

// Five equal bits at the CRC's end are followed by a stuff bit before the
// CRC delimiter (stuffing covers the whole CRC sequence): the receivers'
// destuffing agrees, bit by bit and at once.
TEST(CanTiming, StuffBitAfterTheCrcsLastBit) {
    Frame f;
    for (f.id = 0; f.id <= 0x7FF; ++f.id) {
        auto bits = frame_bits(f);
        if (bits[bits.size() - 11].stuff)
            break;
    }
    ASSERT_LE(f.id, 0x7FFu);
    for (bool fast : {true, false}) {
        Bus bus(kBit);
        bus.set_fast_path(fast);
        TestNode a, b;
        bus.attach(a);
        bus.attach(b);
        send(bus, 0, a, f, 0);
        bus.advance_to(1000000);
        ASSERT_EQ(b.received.size(), 1u);
        EXPECT_EQ(b.received[0].second, f);
        EXPECT_EQ(a.transmitted[0].first, kSof + frame_length_bits(f) * kBit);
        EXPECT_TRUE(b.errors.empty());
    }
}

// A flip seen by one receiver only, in the data field: its CRC fails, it
// withholds nothing (the others acknowledge) and flags after the ACK
// delimiter; the transmitter reads that flag in EOF as a bit error, the other
// receiver as a form error, and the frame is sent again, received once.
TEST(CanTiming, CrcErrorAtOneReceiverMakesTheFrameRepeat) {
    Bus bus(kBit);
    TestNode a, b, c;
    bus.attach(a);
    bus.attach(b);
    bus.attach(c);
    Frame f = frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF});
    bus.add_fault(BitFlipAt{kSof + 25 * kBit, 1}); // inside 0xDE, no stuff bit near
    send(bus, 0, a, f, 0);
    bus.advance_to(1000000);
    const uint64_t ack_delim = 34 + 32 + 2 + 2; // bit index after SOF
    ASSERT_EQ(b.errors.size(), 1u);
    EXPECT_EQ(b.errors[0], std::make_pair(kSof + (ack_delim + 1) * kBit, ErrorType::Crc));
    ASSERT_EQ(a.errors.size(), 1u);
    EXPECT_EQ(a.errors[0], std::make_pair(kSof + (ack_delim + 2) * kBit, ErrorType::Bit));
    ASSERT_EQ(c.errors.size(), 1u);
    EXPECT_EQ(c.errors[0], std::make_pair(kSof + (ack_delim + 2) * kBit, ErrorType::Form));
    EXPECT_EQ(b.received.size(), 1u);
    EXPECT_EQ(c.received.size(), 1u);
    EXPECT_EQ(a.transmitted.size(), 1u);
    // b: +1 for the CRC error, +8 because the others' flags, one bit behind
    // its own, make the first bit after its flag dominant (rule 2), -1 for
    // the repeat.  a: +8 for its bit error, -1 for its success.
    EXPECT_EQ(bus.counters(1).rec, 8);
    EXPECT_EQ(bus.counters(2).rec, 0);
    EXPECT_EQ(bus.counters(0).tec, 7);
}

// A controller whose frames each have a due time, announced all at once and
// never again (decisions C19): the node asks at every announced time, so
// each frame starts at the same offset after its due time.
TEST(CanTiming, FramesAnnouncedForLaterGoAtTheirTimes) {
    struct Timed : TestNode {
        uint64_t period = 100000;
        std::optional<Frame> next_frame(uint64_t now) override {
            if (queue.empty() || transmitted.size() * period > now)
                return std::nullopt;
            return queue.front();
        }
    };
    for (bool fast : {true, false}) {
        Bus bus(kBit);
        bus.set_fast_path(fast);
        Timed a;
        TestNode b;
        bus.attach(a);
        bus.attach(b);
        for (uint64_t t : {0, 300000, 200000, 100000, 400000}) {
            a.queue.push_back(frame(0x100, {0x5A}));
            bus.frame_ready(0, t);
        }
        bus.advance_to(1000000);
        ASSERT_EQ(a.transmitted.size(), 5u) << (fast ? "fast path" : "bit by bit");
        for (std::size_t i = 1; i < 5; ++i)
            EXPECT_EQ(a.transmitted[i].first, a.transmitted[0].first + i * a.period) << i;
    }
}
