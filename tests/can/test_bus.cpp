// Faults, mismatched bit rates, determinism, and the frame-at-once path
// against the bit-by-bit one.
#include "test_node.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace can_test;

namespace {
constexpr uint64_t kBit = 2000; // 500 kbit/s

struct Outcome {
    std::string candump;
    std::vector<std::string> events;
    std::vector<std::string> order; // every callback and logged frame, as made
    Counters c0, c1, c2;
};

// Nodes trading frames for 20 ms under the given faults: node i at
// sample[i] into its 2 us bit (the default 87.5 %: 1750 ns), the bus run in
// steps of step_ns between the requests (0: straight to each request).
// Requests go out every 500 us (frames of at most 99 bits, 198 us: idle
// gaps between them), every 4th with a second node contending.
struct Traffic {
    std::vector<uint64_t> sample{1750, 1750, 1750};
    uint64_t step_ns = 0;
};

Outcome traffic(const std::vector<std::string> &specs, bool fast = true, const Traffic &how = {},
                Bus::Stats *stats = nullptr) {
    Bus bus(kBit);
    bus.set_fast_path(fast);
    std::vector<TestNode> n(how.sample.size());
    std::vector<std::string> order;
    for (size_t i = 0; i < n.size(); ++i) {
        bus.attach(n[i], NodeConfig{kBit, static_cast<unsigned>(how.sample[i] * 1000 / kBit)});
        n[i].all = &order;
        n[i].tag = std::to_string(i);
    }
    for (const auto &s : specs)
        bus.add_fault(parse_fault(s));
    std::ostringstream log;
    CandumpWriter w(log);
    bus.on_frame([&](uint64_t t, const Frame &f) {
        w.write(t, f);
        order.push_back("log " + std::to_string(t));
    });
    const int k = static_cast<int>(n.size());
    for (int i = 0; i < 40; ++i) {
        uint64_t t = static_cast<uint64_t>(i) * 500000;
        for (uint64_t s = bus.now(); how.step_ns && s < t; s += how.step_ns)
            bus.advance_to(s);
        bus.advance_to(t);
        send(bus, i % k, n[i % k], frame(0x100 + (i % k) * 0x10 + i % 5, {uint8_t(i), 0xAA, 0x55}), t);
        if (i % 4 == 0)
            send(bus, (i + 1) % k, n[(i + 1) % k], frame(0x7F0 - i, {uint8_t(i)}, i % 8 == 0), t);
    }
    bus.advance_to(40000000);
    Outcome r{log.str(), {}, order, bus.counters(0), bus.counters(1), bus.counters(2)};
    for (auto &x : n)
        for (auto &e : x.log)
            r.events.push_back(std::to_string(&x - n.data()) + " " + e);
    if (stats)
        *stats = bus.stats();
    return r;
}

const std::vector<std::vector<std::string>> kFaultCases{
    {},
    {"bitflip:p=2e-3:seed=5"},
    {"bitflip:p=3e-2:seed=3:node=0:to=15ms"}, // node 0 to error-passive or bus-off
    {"bitflip:t=3.1ms:node=1", "noack:from=6ms:to=7ms"},
    {"disconnect:node=2:from=2ms:to=9ms"},
    {"stuck-dominant:from=4ms:to=4.2ms"},
    {"disconnect:node=1:from=1001900ns:to=5ms", "stuck-dominant:from=7001900ns:to=7010us"},
    {"babble:node=1:id=0x050:data=11:from=10ms:to=12ms"}};

void expect_same(const std::vector<std::string> &specs, const Traffic &how) {
    Outcome fast = traffic(specs, true, how), slow = traffic(specs, false, how);
    EXPECT_EQ(fast.events, slow.events) << specs.size();
    EXPECT_EQ(fast.order, slow.order) << specs.size(); // ties at one instant in sampling order
    EXPECT_EQ(fast.candump, slow.candump);
    EXPECT_EQ(fast.c1, slow.c1);
    EXPECT_FALSE(fast.candump.empty());
    EXPECT_EQ(fast.c0, slow.c0);
    EXPECT_EQ(fast.c2, slow.c2);
}
} // namespace

TEST(CanBus, FrameAtOnceMatchesBitByBit) {
    for (const auto &specs : kFaultCases)
        expect_same(specs, {});
}

// Sample points 60, 70 and 87.5 % (the slaves' CAN modules take 70 %, the
// master stand-in 87.5 %), four nodes so that the contending pairs change,
// the bus advanced in 337 ns steps (an idle skip then leaves the nodes with
// earlier sample points a cell ahead of the others) or straight to each
// request: at once and bit by bit agree, with and without faults.
TEST(CanBus, FrameAtOnceWithMixedSamplePointsMatchesBitByBit) {
    for (uint64_t step : {0u, 337u})
        for (const auto &specs : kFaultCases)
            expect_same(specs, {{1400, 1750, 1200, 1750}, step});
}

// Without faults every frame is computed at once, whatever the sample
// points and however the idle time before it was skipped: 40 requests and
// 10 contenders (i % 4 == 0), 50 frames.
TEST(CanBus, EveryCleanFrameIsAtOnceWithMixedSamplePoints) {
    for (uint64_t step : {0u, 337u, 1000u}) {
        Bus::Stats s;
        traffic({}, true, {{1400, 1750, 1200, 1750}, step}, &s);
        EXPECT_EQ(s.frames, 50u) << step;
        EXPECT_EQ(s.frames_at_once, 50u) << step;
    }
}

// Five nodes requesting at once at three sample points (1 us bits): all
// take the requests at 5300 ns in cell 5, SOF at 6 us.  0x100 wins; its
// frame bits: SOF, ID10..ID3 = 0 0 1 0 0 0 0 0, a stuff bit 1 (frame bit
// 9), ID2..ID0 = 0 0 0 (bits 10..12).  Each loser sends recessive where it
// first differs, and loses at the end of that bit: 0x300 at ID9 (bit 2, 9
// us), 0x180 at ID7 (bit 4, 11 us), 0x102 at ID1 (bit 11, 18 us), 0x101 at
// ID0 (bit 12, 19 us).  Then they go in identifier order, each arbitration
// at once and as bit by bit.
TEST(CanBus, SeveralContendersAtOnceMatchBitByBit) {
    const uint64_t sample[5] = {700, 875, 700, 600, 875};
    const uint32_t id[5] = {0x300, 0x101, 0x180, 0x100, 0x102};
    const uint64_t first_loss[5] = {9000, 19000, 11000, 0, 18000};
    std::vector<std::string> logs[2];
    for (bool fast : {false, true}) {
        Bus bus(1000);
        bus.set_fast_path(fast);
        TestNode n[5];
        for (int i = 0; i < 5; ++i)
            bus.attach(n[i], NodeConfig{1000, static_cast<unsigned>(sample[i])});
        bus.advance_to(5300);
        for (int i = 0; i < 5; ++i)
            send(bus, i, n[i], frame(id[i], {uint8_t(i), 0x0F}), 5300);
        bus.advance_to(2000000);
        EXPECT_TRUE(n[3].lost.empty());
        for (int i : {0, 1, 2, 4})
            EXPECT_EQ(n[i].lost.at(0), first_loss[i]) << i;
        for (int i = 0; i < 5; ++i)
            for (auto &e : n[i].log)
                logs[fast].push_back(std::to_string(i) + " " + e);
        auto sent = [&](int i) { return n[i].transmitted.at(0).first; };
        EXPECT_TRUE(sent(3) < sent(1) && sent(1) < sent(4) && sent(4) < sent(2) && sent(2) < sent(0));
        EXPECT_EQ(bus.stats().frames, 5u);
        EXPECT_EQ(bus.stats().frames_at_once, fast ? 5u : 0u);
    }
    EXPECT_EQ(logs[0], logs[1]);
}

TEST(CanBus, SameSeedSameLogOtherSeedOtherLog) {
    Outcome a = traffic({"bitflip:p=1e-3:seed=7"}), b = traffic({"bitflip:p=1e-3:seed=7"}),
            c = traffic({"bitflip:p=1e-3:seed=8"});
    EXPECT_EQ(a.candump, b.candump);
    EXPECT_EQ(a.events, b.events);
    EXPECT_NE(a.candump, c.candump);
    EXPECT_NE(a.events, traffic({}).events); // the flips did something
}

// 0x10 with 01 02 is 64 bits (4 stuff bits): SOF in cell k, the ACK slot
// in cell k + 55.  Without an ACK, a finds the ACK error at the end of the
// slot (rule 3: TEC + 8) and flags in the 6 cells after; b reads the flag's
// first bit as a dominant ACK delimiter, a form error one cell later (rule
// 1: REC + 1), and flags until k + 62.  Then the delimiter (k + 63..70) and
// the intermission (k + 71..73): the next SOF is in cell k + 74.  SOFs in
// cells 1, 75, 149, ..., 445; the ACK slot of the 7th starts at 445 + 55 =
// 500 cells = 1 ms, where noack's span ends (to= is exclusive): b
// acknowledges it.  So 6 ACK errors, at 2000 (57 + 74 j) ns, and b receives
// at the end of the 6th EOF bit, cell 445 + 63 = 508: 1.016 ms.  TEC 6 x 8
// - 1 = 47 (rule 7), REC 6 - 1 = 5 (rule 8).
TEST(CanBus, NoAckGivesAckErrorsInItsSpan) {
    Bus bus(kBit);
    TestNode a, b;
    bus.attach(a);
    bus.attach(b);
    bus.add_fault(parse_fault("noack:from=0ms:to=1ms"));
    const Frame f = frame(0x10, {1, 2});
    ASSERT_EQ(frame_length_bits(f), 64);
    send(bus, 0, a, f, 0);
    bus.advance_to(5000000);
    std::vector<std::pair<uint64_t, ErrorType>> expected;
    for (uint64_t j = 0; j < 6; ++j)
        expected.emplace_back(2000 * (57 + 74 * j), ErrorType::Ack);
    EXPECT_EQ(a.errors, expected);
    EXPECT_EQ(b.errors.size(), 6u);
    ASSERT_EQ(b.received.size(), 1u);
    EXPECT_EQ(b.received[0].first, 1016000u);
    EXPECT_EQ(bus.counters(0), (Counters{47, 0, ErrorState::Active}));
    EXPECT_EQ(bus.counters(1), (Counters{0, 5, ErrorState::Active}));
}

// a's first frame, 0x10 with 01 (56 bits), is valid for b at the end of
// cell 56 (112 us).  From 2 ms b is away and a alone: 0x11 with 02 is 55
// bits, SOF in cell 1001, ACK slot 46 cells later, the ACK error at its end
// (2.096 ms), the flag 6 cells, the delimiter 8, the intermission 3: SOFs
// 64 cells apart (a alone sees no other flag), ACK errors at 2.096 ms +
// 128 us j.  The 8th attempt's flag fills cells 1496..1501; b is back at 3
// ms (cell 1500), integrates on the 11 recessive cells 1502..1512 (the
// delimiter and the intermission) and is idle for the SOF in cell 1513,
// which it acknowledges: valid at the end of cell 1513 + 54 = 1567, 3.134
// ms.  8 ACK errors, TEC 8 x 8 - 1 = 63; b counted nothing.
TEST(CanBus, DisconnectedNodeMissesFramesAndIntegratesOnReturn) {
    Bus bus(kBit);
    TestNode a, b;
    bus.attach(a);
    bus.attach(b);
    bus.add_fault(parse_fault("disconnect:node=1:from=1ms:to=3ms"));
    send(bus, 0, a, frame(0x10, {1}), 0);
    bus.advance_to(2000000);
    send(bus, 0, a, frame(0x11, {2}), 2000000); // b is away: no ACK
    bus.advance_to(2900000);
    ASSERT_EQ(b.received.size(), 1u);
    EXPECT_EQ(b.received[0].first, 112000u);
    EXPECT_EQ(a.errors.size(), 7u);
    bus.advance_to(6000000);
    std::vector<std::pair<uint64_t, ErrorType>> expected;
    for (uint64_t j = 0; j < 8; ++j)
        expected.emplace_back(2096000 + 128000 * j, ErrorType::Ack);
    EXPECT_EQ(a.errors, expected);
    ASSERT_EQ(b.received.size(), 2u);
    EXPECT_EQ(b.received[1].second, frame(0x11, {2}));
    EXPECT_EQ(b.received[1].first, 3134000u);
    EXPECT_TRUE(b.errors.empty());
    EXPECT_EQ(bus.counters(0), (Counters{63, 0, ErrorState::Active}));
    EXPECT_EQ(bus.counters(1), Counters{});
}

TEST(CanBus, DisconnectedTransmitterIsALoneNode) {
    Bus bus(kBit);
    TestNode a, b;
    bus.attach(a);
    bus.attach(b);
    bus.add_fault(parse_fault("disconnect:node=0:from=0ms"));
    send(bus, 0, a, frame(0x10, {1}), 0);
    bus.advance_to(10000000);
    EXPECT_TRUE(b.received.empty());
    EXPECT_TRUE(b.errors.empty());
    EXPECT_EQ(bus.counters(0), (Counters{128, 0, ErrorState::Passive}));
}

// The babble, 0x000 with FF, is 57 bits; b's 0x100 with 01 differs from
// it first at ID8 (frame bit 3, not a stuff bit): b sends it recessive,
// reads dominant and loses at the end of cell 4 (SOF in cell 1).  Each
// babble frame and its intermission take 60 cells, and both start again
// together: losses at 10 us + 120 us k.  The babbler is asked at the sample
// of the cell before each SOF, 2000 (60 k) + 1750 ns, inside the fault's
// span up to k = 41: 42 babble frames, each valid for c at the end of cell
// 60 k + 57 (the last at 5.034 ms), 41 of the losses and 40 frames by 4.9
// ms.  At k = 42 the babble is over and b's frame (55 bits) starts in cell
// 2521: sent at 2000 x (2521 + 55) = 5.152 ms.
TEST(CanBus, BabblingNodeStarvesHigherIdentifiers) {
    Bus bus(kBit);
    TestNode a, b, c;
    bus.attach(a);
    bus.attach(b);
    bus.attach(c);
    bus.add_fault(parse_fault("babble:node=0:id=0x000:data=FF:from=0ms:to=5ms"));
    send(bus, 1, b, frame(0x100, {1}), 0);
    bus.advance_to(4900000);
    EXPECT_TRUE(b.transmitted.empty());
    EXPECT_EQ(b.lost.size(), 41u);
    EXPECT_TRUE(a.transmitted.empty()); // the babble is not a's own frame
    EXPECT_EQ(c.received.size(), 40u);
    bus.advance_to(8000000);
    std::vector<uint64_t> losses;
    for (uint64_t k = 0; k < 42; ++k)
        losses.push_back(10000 + 120000 * k);
    EXPECT_EQ(b.lost, losses);
    ASSERT_EQ(c.received.size(), 43u);
    EXPECT_EQ(c.received[41], std::make_pair(uint64_t{5034000}, frame(0x000, {0xFF})));
    ASSERT_EQ(b.transmitted.size(), 1u);
    EXPECT_EQ(b.transmitted[0].first, 5152000u);
    for (int n = 0; n < 3; ++n)
        EXPECT_EQ(bus.counters(n), Counters{}) << n;
}

// The bus held dominant over cells 50..299 (100 to 600 us at 2 us a bit;
// cell c is [2000 c, 2000 (c + 1)) ns) while a sends 0x10 with 01..08
// (SOF in cell 1, frame bit i in cell 1 + i).  Its bits 49..53 (cells
// 50..54) are dominant, bit 54 the stuff bit after them: a sends it
// recessive and reads dominant, a bit error (rule 3: TEC 8); b reads a 6th
// dominant bit, a stuff error (rule 1: REC 1); both at the end of cell 55,
// 112 us.  Both flags fill cells 56..61, then each waits for a recessive
// bit through the 238 dominant cells 62..299.  Rule 2: b's first one costs
// it 8 (REC 9).  Rule 6: every 8th of them, cell 61 + 8k (k = 1..29, ending
// at 2000 (62 + 8k) ns), costs 8 to the transmitter and to the receiver:
// TEC 8 + 8k, REC 9 + 8k.  k = 11: TEC 96, REC 97, both error-warning at
// 300 us; k = 15: TEC 128, REC 129, error-passive at 364 us; k = 29: TEC
// 240, REC 241.  Cell 300 is recessive: delimiters 300..307, intermission
// 308..310, and a, error-passive, suspends 311..318, so SOF is in cell 319
// (638 us).  The 120-bit frame is valid for b at 638 + 119 x 2 = 876 us
// (rule 8: REC 241 -> 127, back to error-warning) and sent at 878 us
// (rule 7: TEC 239).
TEST(CanBus, StuckDominantDrivesTransmitterErrors) {
    using States = std::vector<std::pair<uint64_t, Counters>>;
    using Errors = std::vector<std::pair<uint64_t, ErrorType>>;
    Bus bus(kBit);
    TestNode a, b;
    bus.attach(a);
    bus.attach(b);
    bus.add_fault(parse_fault("stuck-dominant:from=100us:to=600us"));
    const Frame f = frame(0x10, {1, 2, 3, 4, 5, 6, 7, 8});
    ASSERT_EQ(frame_length_bits(f), 120);
    send(bus, 0, a, f, 0);
    bus.advance_to(600000);
    EXPECT_EQ(a.errors, (Errors{{112000, ErrorType::Bit}}));
    EXPECT_EQ(b.errors, (Errors{{112000, ErrorType::Stuff}}));
    EXPECT_EQ(bus.counters(0), (Counters{240, 0, ErrorState::Passive}));
    EXPECT_EQ(bus.counters(1), (Counters{0, 241, ErrorState::Passive}));
    bus.advance_to(5000000);
    EXPECT_EQ(a.states, (States{{300000, {96, 0, ErrorState::Warning}}, {364000, {128, 0, ErrorState::Passive}}}));
    EXPECT_EQ(b.states, (States{{300000, {0, 97, ErrorState::Warning}},
                                {364000, {0, 129, ErrorState::Passive}},
                                {876000, {0, 127, ErrorState::Warning}}}));
    ASSERT_EQ(b.received.size(), 1u); // sent again once the bus is free
    EXPECT_EQ(b.received[0].first, 876000u);
    ASSERT_EQ(a.transmitted.size(), 1u);
    EXPECT_EQ(a.transmitted[0].first, 878000u);
    EXPECT_EQ(a.errors.size(), 1u);
    EXPECT_EQ(bus.counters(0), (Counters{239, 0, ErrorState::Passive}));
}

// A node on half the bus's bit rate: its frames reach the others as errors,
// and it cannot receive theirs.  Its own error flags destroy their frames
// until its REC makes it error-passive; then the two good nodes talk.
// slow's SOF is at 2 us (its cells are 2 us); a and b (1 us cells)
// hard-synchronise on it and read each of its bits twice: SOF, ID10, ID9 of
// 0x123 are dominant, six samples, a stuff error at the end of their cell
// 7 (8 us; rule 1: REC 1).  Their flags (8..14 us) meet slow's ID8, sent
// recessive: slow loses arbitration at the end of that bit (10 us), reads
// dominant twice more and finds its own stuff error at 14 us (REC 1), then
// flags for 6 of its bits (14..26 us).  a and b read it as dominant after
// their flags: the first costs 8 (rule 2), the 8th 8 more (rule 6, at 22
// us): REC + 17 a round.  slow's delimiter and intermission end at 48 us,
// where it starts again: rounds 46 us apart, 7 of them by 300 us (the last
// SOF at 278 us), REC 7 x 17 = 119 for a and b (error-warning at 102, the
// 6th round's rule-6 count at 252 us) and 7 for slow.
TEST(CanBus, MismatchedBitRateSeesAndCausesErrors) {
    Bus bus(1000);
    TestNode a, b, slow;
    bus.attach(a);
    bus.attach(b);
    bus.attach(slow, NodeConfig{2000});
    send(bus, 2, slow, frame(0x123, {0xDE, 0xAD}), 0);
    bus.advance_to(300000);
    EXPECT_TRUE(a.received.empty());
    std::vector<std::pair<uint64_t, ErrorType>> flagged, own;
    std::vector<uint64_t> lost;
    for (uint64_t r = 0; r < 7; ++r) {
        flagged.emplace_back(8000 + 46000 * r, ErrorType::Stuff);
        own.emplace_back(14000 + 46000 * r, ErrorType::Stuff);
        lost.push_back(10000 + 46000 * r);
    }
    EXPECT_EQ(a.errors, flagged);
    EXPECT_EQ(b.errors, flagged);
    EXPECT_EQ(slow.errors, own);
    EXPECT_EQ(slow.lost, lost);
    EXPECT_EQ(a.states, (std::vector<std::pair<uint64_t, Counters>>{{252000, {0, 102, ErrorState::Warning}}}));
    EXPECT_EQ(bus.counters(0), (Counters{0, 119, ErrorState::Warning}));
    EXPECT_EQ(bus.counters(2), (Counters{0, 7, ErrorState::Active}));
    slow.queue.clear();
    bus.advance_to(2000000);
    // a's frame, misread by slow bit after bit: each error slow finds costs
    // it 1 (rule 1) and never 8, since a and b go error-passive at their
    // first errors here (REC 119 + 1 + 8, rules 1 and 2) and their active
    // flags end inside slow's 12 us ones, so slow never reads a dominant bit
    // after its flag (rules 2, 6).  From REC 7: error-warning at the 89th
    // error (96), error-passive at the 121st (128); slow's flags are then
    // recessive and a's frame reaches b.
    send(bus, 0, a, frame(0x321, {1, 2, 3}), 2000000);
    bus.advance_to(30000000);
    EXPECT_TRUE(slow.received.empty());
    std::vector<uint64_t> phase2;
    for (auto [t, e] : slow.errors)
        if (t > 2000000)
            phase2.push_back(t);
    ASSERT_GE(phase2.size(), 121u);
    ASSERT_EQ(slow.states.size(), 2u);
    EXPECT_EQ(slow.states[0], std::make_pair(phase2[88], Counters{0, 96, ErrorState::Warning}));
    EXPECT_EQ(slow.states[1], std::make_pair(phase2[120], Counters{0, 128, ErrorState::Passive}));
    ASSERT_EQ(b.received.size(), 1u);
    EXPECT_GT(b.received[0].first, slow.states.back().first);
}

// 0.5 % off: resynchronising on edges (SJW 1/8 bit) keeps the node in
// step, as on a real bus; without resynchronisation it drifts out of the bit.
// off's own frames pace the bus, a and b follow them within their SJW, so
// they go through either way.  Without resynchronisation off, receiving
// a's 0x300 (73 bits) from SOF S, samples at S + 879 + 1005 n (87.5 % of
// 1005 ns, rounded down): bit n while 879 + 5 n < 1000, bit n + 1 from n =
// 25.  Its 64th sample (n = 63) expects the CRC delimiter and reads bit 64,
// the ACK slot b made dominant: a form error at the end of that cell, S +
// 64 x 1005 = S + 64 320.  Its flag covers a's ACK delimiter sample (S + 65
// 875): a's bit error and b's form error at S + 66 000, 1 680 ns later.
// off's flag (6 of its cells) ends at S + 70 350, before a's and b's (S +
// 72 000): rule 2 adds 8 to its REC at the end of the next cell, 7 x 1 005
// ns after the error; 9 per frame: error-warning at the 11th (99),
// error-passive at the 15th (135).  Its flags are then recessive and a's
// 16th attempt goes through: 15 bit errors for a (TEC 120, error-warning at
// the 12th, 96).
TEST(CanBus, SmallBitRateErrorIsAbsorbedByResynchronisation) {
    for (unsigned sjw : {125u, 0u}) {
        Bus bus(1000);
        TestNode a, b, off;
        bus.attach(a);
        bus.attach(b);
        bus.attach(off, NodeConfig{1005, 875, sjw});
        for (int i = 0; i < 5; ++i) {
            send(bus, 2, off, frame(0x100 + i, {0xDE, 0xAD, 0xBE, 0xEF, 0x00, 0xFF, uint8_t(i), 0x55}), i * 200000);
            send(bus, 0, a, frame(0x300 + i, {0x12, 0x34, uint8_t(i)}), i * 200000 + 100000);
            bus.advance_to(i * 200000 + 100000);
        }
        bus.advance_to(2000000);
        EXPECT_EQ(off.transmitted.size(), 5u) << sjw;
        if (sjw) {
            EXPECT_EQ(b.received.size(), 10u);
            EXPECT_EQ(off.received.size(), 5u);
            EXPECT_TRUE(off.errors.empty());
            EXPECT_TRUE(b.errors.empty());
            continue;
        }
        ASSERT_EQ(frame_length_bits(frame(0x300, {0x12, 0x34, 0})), 73);
        ASSERT_EQ(a.errors.size(), 15u);
        for (std::size_t k = 0; k < a.errors.size(); ++k) {
            auto [t, e] = a.errors[k];
            EXPECT_EQ(e, ErrorType::Bit) << k;
            EXPECT_EQ(b.errors.at(k), std::make_pair(t, ErrorType::Form)) << k;
            EXPECT_EQ(off.errors.at(k), std::make_pair(t - 1680, ErrorType::Form)) << k;
        }
        ASSERT_EQ(off.states.size(), 2u);
        EXPECT_EQ(off.states[0], std::make_pair(off.errors[10].first + 7035, Counters{0, 99, ErrorState::Warning}));
        EXPECT_EQ(off.states[1], std::make_pair(off.errors[14].first + 7035, Counters{0, 135, ErrorState::Passive}));
        ASSERT_FALSE(a.transmitted.empty());
        EXPECT_EQ(a.transmitted[0].second, frame(0x300, {0x12, 0x34, 0}));
        EXPECT_GT(a.transmitted[0].first, off.states[1].first);
        EXPECT_EQ(a.states,
                  (std::vector<std::pair<uint64_t, Counters>>{{a.errors[11].first, {96, 0, ErrorState::Warning}}}));
    }
}

TEST(CanBus, LatencyFigureAndNextEvent) {
    Bus bus(1000);
    EXPECT_EQ(bus.min_frame_latency_ns(), 43000u);
    TestNode a, b;
    bus.attach(a);
    bus.attach(b);
    EXPECT_EQ(bus.next_event_time(), kForever);
    send(bus, 0, a, frame(0x1, {}), 0);
    EXPECT_LE(bus.next_event_time(), 875u);
    bus.advance_to(10000);
    // The frame is computed at once; its delivery is the next callback.
    EXPECT_EQ(bus.next_event_time(), 1000u + (frame_length_bits(frame(0x1, {})) - 1) * 1000u);
    bus.advance_to(bus.next_event_time() - 1);
    EXPECT_TRUE(b.received.empty());
    bus.advance_to(bus.next_event_time());
    EXPECT_EQ(b.received.size(), 1u);
}

// After a frame at once the intermission is counted without the engine.
// SOF at 1 us; the last EOF bit's cell at 1 us + (length - 1) bits, then
// three intermission bits, sampled at 70 %.  A transmitter with nothing more
// to send leaves the bus nothing to do after its success; one with a second
// frame queued asks for it at the sample that ends its intermission, the
// bus's only event there, and sends it from the next cell.
TEST(CanBus, TheIntermissionAfterAFrameAtOnceIsAtMostOneEvent) {
    auto len = static_cast<uint64_t>(frame_length_bits(frame(0x1, {0x5A})));
    uint64_t last_space_bit = 1000 + (len - 1 + 3) * 1000;
    for (int frames : {1, 2}) {
        Bus bus(1000);
        TestNode a, b, c;
        bus.attach(a, NodeConfig{1000, 700});
        bus.attach(b, NodeConfig{1000, 875});
        bus.attach(c, NodeConfig{1000, 700});
        for (int i = 0; i < frames; ++i)
            send(bus, 0, a, frame(0x1, {0x5A}), 0);
        bus.advance_to(1000 + len * 1000);
        ASSERT_EQ(a.transmitted.size(), 1u);
        EXPECT_EQ(a.transmitted[0].first, 1000 + len * 1000);
        if (frames == 1) {
            EXPECT_EQ(bus.next_event_time(), kForever);
            continue;
        }
        EXPECT_EQ(bus.next_event_time(), last_space_bit + 700);
        bus.advance_to(200000);
        ASSERT_EQ(a.transmitted.size(), 2u);
        EXPECT_EQ(a.transmitted[1].first, last_space_bit + 1000 + len * 1000);
        EXPECT_EQ(bus.stats().frames_at_once, 2u);
    }
}

// A second node asks to send at instants from the frame's last bits to
// past the intermission, in 250 ns steps, the bus advanced as a System
// does (to the request, then on): the second frame starts where the bit
// engine starts it, and both are computed at once.
TEST(CanBus, ARequestDuringTheIntermissionStartsAsBitByBit) {
    auto len = static_cast<uint64_t>(frame_length_bits(frame(0x1, {0x5A})));
    for (uint64_t at = 1000 + (len - 2) * 1000; at < 1000 + (len + 5) * 1000; at += 250) {
        std::vector<std::string> logs[2];
        for (bool fast : {false, true}) {
            Bus bus(1000);
            bus.set_fast_path(fast);
            TestNode n[3];
            const unsigned sample[3] = {700, 875, 700};
            for (int i = 0; i < 3; ++i)
                bus.attach(n[i], NodeConfig{1000, sample[i]});
            send(bus, 0, n[0], frame(0x1, {0x5A}), 0);
            bus.advance_to(at);
            send(bus, 1, n[1], frame(0x2, {0xA5}), at);
            bus.advance_to(1000000);
            for (int i = 0; i < 3; ++i)
                for (auto &e : n[i].log)
                    logs[fast].push_back(std::to_string(i) + " " + e);
            EXPECT_EQ(n[1].transmitted.size(), 1u) << at;
            EXPECT_EQ(bus.stats().frames_at_once, fast ? 2u : 0u) << at;
        }
        EXPECT_EQ(logs[0], logs[1]) << at;
    }
}

// Retiming keeps the node's grid of 1 us cells: the new timing starts with
// the cell at 3000 ns, the first at or after 2500.  A request at 3750 ns is
// then past that cell's sample point (3700, 70 %), so it is taken at 4700
// and SOF is at 5000; at the default 87.5 % it would have been taken at
// 3875 and SOF would have been at 4000.  A node retimed to a shorter bit
// shortens the bus's frame latency.
TEST(CanBus, RetimedNodeKeepsItsGridAndTakesTheNewSamplePoint) {
    for (bool retimed : {false, true}) {
        Bus bus(1000);
        TestNode a, b;
        bus.attach(a);
        bus.attach(b);
        bus.advance_to(2500);
        if (retimed)
            bus.retime(1, {1000, 700, 100}, 2500);
        EXPECT_EQ(bus.timing(1).sample_ns, retimed ? 700u : 875u);
        EXPECT_EQ(bus.timing(1).sjw_ns, retimed ? 100u : 125u);
        Frame f = frame(0x123, {1});
        send(bus, 1, b, f, 3750);
        bus.advance_to(200000);
        ASSERT_EQ(a.received.size(), 1u);
        uint64_t sof = retimed ? 5000 : 4000;
        EXPECT_EQ(a.received[0].first, sof + (frame_length_bits(f) - 1) * 1000);
    }
    Bus bus(1000);
    TestNode a;
    bus.attach(a);
    bus.retime(0, {500, 350, 50}, 0);
    EXPECT_EQ(bus.min_frame_latency_ns(), 43u * 500);
}

// A silent node drives nothing: a lone transmitter's frame gets no ACK (TEC
// to 128 as when alone) and the silent node's counters never change.  With
// a third node to acknowledge, the silent node receives the frame.  Bit by
// bit and at once agree.
// Alone, a sends 0x123 with 01 (55 bits) from cell 1 (1 us cells): the ACK
// error at the end of the slot, cell 47 (48 us), flag 6, delimiter 8,
// intermission 3: 64 cells a frame; the 16th error (1.008 ms) takes TEC to
// 128.  Error-passive, its flag is recessive and meets no dominant bit, so
// ACK errors count no more (rule 3, exception 1), and it suspends 8 more
// cells: 72 a frame, 13 more errors by 2 ms.  s reads the first flag bit as
// a dominant ACK delimiter (form error, 49 us); its own flag is the passive
// kind, done after 6 equal bits (cell 59); its delimiter's 6th cell holds
// a's next SOF (cell 65): a second form error, 66 us.  It reads that frame
// as flag until a's error flag gives it 6 equal bits, and is idle again for
// the frame after: 2 errors every 2 frames, 16 while a is error-active (49
// and 66 us + 128 us j).  The 16th frame ends the same way, so s is idle
// for every passive-flag frame, which is valid for it at the end of the
// 6th EOF bit: 1.087 ms + 72 us j, 13 by 2 ms.
struct SilentNode : TestNode {
    bool silent(uint64_t) const override { return true; }
};

TEST(CanBus, SilentNodeNeitherAcknowledgesNorSendsErrorFlagsButReceives) {
    for (bool fast : {true, false}) {
        Bus bus(1000);
        bus.set_fast_path(fast);
        TestNode a;
        SilentNode s;
        bus.attach(a);
        bus.attach(s);
        send(bus, 0, a, frame(0x123, {1}), 0);
        bus.advance_to(2000000);
        EXPECT_TRUE(a.transmitted.empty());
        EXPECT_EQ(bus.counters(0).tec, 128);
        EXPECT_EQ(bus.counters(1), Counters{});
        EXPECT_TRUE(s.states.empty());
        std::vector<std::pair<uint64_t, ErrorType>> acks, forms; // it sees the errors, without flagging them
        std::vector<uint64_t> valid, got;
        for (uint64_t j = 0; j < 16; ++j)
            acks.emplace_back(48000 + 64000 * j, ErrorType::Ack);
        for (uint64_t j = 0; j < 13; ++j) {
            acks.emplace_back(1080000 + 72000 * j, ErrorType::Ack);
            valid.push_back(1087000 + 72000 * j);
        }
        for (uint64_t j = 0; j < 8; ++j)
            for (uint64_t t : {49000, 66000})
                forms.emplace_back(t + 128000 * j, ErrorType::Form);
        for (auto &[t, f] : s.received)
            got.push_back(t);
        EXPECT_EQ(a.errors, acks) << fast;
        EXPECT_EQ(s.errors, forms) << fast;
        EXPECT_EQ(got, valid) << fast;
    }
    std::vector<std::string> logs[2];
    for (bool fast : {true, false}) {
        Bus bus(1000);
        bus.set_fast_path(fast);
        TestNode a, c;
        SilentNode s;
        bus.attach(a);
        bus.attach(s);
        bus.attach(c);
        send(bus, 0, a, frame(0x123, {1}), 0);
        bus.advance_to(200000);
        EXPECT_EQ(a.transmitted.size(), 1u);
        ASSERT_EQ(s.received.size(), 1u);
        EXPECT_EQ(s.received[0].first, c.received.at(0).first);
        EXPECT_TRUE(s.states.empty());
        EXPECT_EQ(bus.stats().frames_at_once, fast ? 1u : 0u); // c acknowledges, so at once
        logs[fast] = s.log;
    }
    EXPECT_EQ(logs[0], logs[1]);
}

namespace {
// A node on a clock of its own, as an MCU's CAN module: it keeps what the
// bus posts and makes the callbacks itself as its clock passes them.
struct InboxNode : TestNode, Inbox {
    std::deque<Report> inbox;
    uint64_t clock = 0;
    bool late = false; // a report came for a time its clock had passed
    void post(const Report &r) override {
        late = late || r.when < clock;
        inbox.push_back(r);
    }
    void run_to(uint64_t t) {
        clock = t;
        for (; !inbox.empty() && inbox.front().when <= t; inbox.pop_front())
            deliver(*this, inbox.front());
    }
};

struct Driven {
    std::vector<std::string> events;
    std::string candump;
    std::vector<Counters> counters;
    uint64_t windows = 0;
    bool late = false;
};

// traffic()'s requests on three nodes, the bus driven as a System drives it:
// windows end at its next event or at a request, the nodes run to the end
// (making the callbacks due by then, with inboxes), then the bus gets there.
Driven driven(const std::vector<std::string> &specs, bool inboxes) {
    Bus bus(kBit);
    std::vector<InboxNode> n(3);
    for (auto &x : n)
        bus.attach(x, NodeConfig{}, inboxes ? &x : nullptr);
    for (const auto &s : specs)
        bus.add_fault(parse_fault(s));
    std::ostringstream log;
    CandumpWriter w(log);
    bus.on_frame([&](uint64_t t, const Frame &f) { w.write(t, f); });
    Driven d;
    auto window_to = [&](uint64_t t) {
        ++d.windows;
        for (auto &x : n)
            x.run_to(t);
        bus.advance_to(t);
    };
    for (int i = 0; i <= 40; ++i) {
        uint64_t t = static_cast<uint64_t>(i) * 500000;
        while (bus.next_event_time() < t)
            window_to(bus.next_event_time());
        window_to(t);
        if (i == 40)
            break;
        send(bus, i % 3, n[i % 3], frame(0x100 + (i % 3) * 0x10 + i % 5, {uint8_t(i), 0xAA, 0x55}), t);
        if (i % 4 == 0)
            send(bus, (i + 1) % 3, n[(i + 1) % 3], frame(0x7F0 - i, {uint8_t(i)}, i % 8 == 0), t);
    }
    d.candump = log.str();
    for (size_t i = 0; i < n.size(); ++i) {
        for (auto &e : n[i].log)
            d.events.push_back(std::to_string(i) + " " + e);
        d.counters.push_back(bus.counters(static_cast<int>(i)));
        d.late = d.late || n[i].late;
    }
    return d;
}
} // namespace

// Nodes with inboxes (decisions C23) get every report before its time and,
// making the callbacks at their own clocks, see what nodes called by the bus
// see, faults and all; the bus stops them only to decide who sends.  Without
// faults, of 40 request instants and 50 frames (10 contenders): a window to
// each request and one to each frame's decision, against one more to each
// frame's delivery, one to its transmitter's success and one to each of the
// 10 losers' lost arbitration with callbacks at the bus's windows.
TEST(CanBus, InboxNodesSeeWhatCalledNodesSeeWithWindowsOnlyToDecide) {
    for (const auto &specs : kFaultCases) {
        Driven called = driven(specs, false), posted = driven(specs, true);
        EXPECT_FALSE(posted.late) << specs.size();
        EXPECT_EQ(posted.events, called.events) << specs.size();
        EXPECT_EQ(posted.candump, called.candump) << specs.size();
        EXPECT_EQ(posted.counters, called.counters) << specs.size();
        EXPECT_LE(posted.windows, called.windows) << specs.size();
    }
    Driven called = driven({}, false), posted = driven({}, true);
    EXPECT_EQ(posted.windows, 41u + 50u);
    EXPECT_EQ(called.windows, 41u + 50u + 50u + 50u + 10u);
}
