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
    Counters c0, c1, c2;
};

// Three nodes trading frames for 20 ms under the given faults.
Outcome traffic(const std::vector<std::string> &specs, bool fast = true) {
    Bus bus(kBit);
    bus.set_fast_path(fast);
    TestNode n[3];
    for (auto &x : n)
        bus.attach(x);
    for (const auto &s : specs)
        bus.add_fault(parse_fault(s));
    std::ostringstream log;
    CandumpWriter w(log);
    bus.on_frame([&](uint64_t t, const Frame &f) { w.write(t, f); });
    for (int i = 0; i < 40; ++i) {
        uint64_t t = static_cast<uint64_t>(i) * 500000;
        bus.advance_to(t);
        send(bus, i % 3, n[i % 3], frame(0x100 + (i % 3) * 0x10 + i % 5, {uint8_t(i), 0xAA, 0x55}), t);
        if (i % 4 == 0)
            send(bus, (i + 1) % 3, n[(i + 1) % 3], frame(0x7F0 - i, {uint8_t(i)}, i % 8 == 0), t);
    }
    bus.advance_to(40000000);
    Outcome r{log.str(), {}, bus.counters(0), bus.counters(1), bus.counters(2)};
    for (auto &x : n)
        for (auto &e : x.log)
            r.events.push_back(std::to_string(&x - n) + " " + e);
    return r;
}
} // namespace

TEST(CanBus, FrameAtOnceMatchesBitByBit) {
    for (const auto &specs : std::vector<std::vector<std::string>>{
             {},
             {"bitflip:p=2e-3:seed=5"},
             {"bitflip:p=3e-2:seed=3:node=0:to=15ms"}, // node 0 to error-passive or bus-off
             {"bitflip:t=3.1ms:node=1", "noack:from=6ms:to=7ms"},
             {"disconnect:node=2:from=2ms:to=9ms"},
             {"stuck-dominant:from=4ms:to=4.2ms"},
             {"disconnect:node=1:from=1001900ns:to=5ms", "stuck-dominant:from=7001900ns:to=7010us"},
             {"babble:node=1:id=0x050:data=11:from=10ms:to=12ms"}}) {
        Outcome fast = traffic(specs, true), slow = traffic(specs, false);
        EXPECT_EQ(fast.events, slow.events) << specs.size();
        EXPECT_EQ(fast.candump, slow.candump);
        EXPECT_EQ(fast.c1, slow.c1);
        EXPECT_FALSE(fast.candump.empty());
        EXPECT_EQ(fast.c0, slow.c0);
    }
}

TEST(CanBus, SameSeedSameLogOtherSeedOtherLog) {
    Outcome a = traffic({"bitflip:p=1e-3:seed=7"}), b = traffic({"bitflip:p=1e-3:seed=7"}),
        c = traffic({"bitflip:p=1e-3:seed=8"});
    EXPECT_EQ(a.candump, b.candump);
    EXPECT_EQ(a.events, b.events);
    EXPECT_NE(a.candump, c.candump);
    EXPECT_NE(a.events, traffic({}).events); // the flips did something
}

TEST(CanBus, NoAckGivesAckErrorsInItsSpan) {
    Bus bus(kBit);
    TestNode a, b;
    bus.attach(a);
    bus.attach(b);
    bus.add_fault(parse_fault("noack:from=0ms:to=1ms"));
    send(bus, 0, a, frame(0x10, {1, 2}), 0);
    bus.advance_to(5000000);
    ASSERT_FALSE(a.errors.empty());
    for (auto &[t, e] : a.errors) {
        EXPECT_EQ(e, ErrorType::Ack);
        EXPECT_LT(t, 1000000u + 100 * kBit);
    }
    ASSERT_EQ(b.received.size(), 1u);
    EXPECT_GE(b.received[0].first, 1000000u);
    EXPECT_EQ(bus.counters(0).tec, static_cast<int>(8 * a.errors.size() - 1));
}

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
    EXPECT_EQ(b.received.size(), 1u);
    EXPECT_FALSE(a.errors.empty());
    EXPECT_EQ(a.errors.back().second, ErrorType::Ack);
    bus.advance_to(6000000);
    ASSERT_EQ(b.received.size(), 2u);
    EXPECT_EQ(b.received[1].second, frame(0x11, {2}));
    // b waited for 11 recessive bits after it came back.
    EXPECT_GE(b.received[1].first, 3000000u + 11 * kBit);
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
    EXPECT_GT(b.lost.size(), 10u);
    EXPECT_TRUE(a.transmitted.empty()); // the babble is not a's own frame
    EXPECT_GT(c.received.size(), 10u);
    bus.advance_to(8000000);
    EXPECT_EQ(b.transmitted.size(), 1u);
}

TEST(CanBus, StuckDominantDrivesTransmitterErrors) {
    Bus bus(kBit);
    TestNode a, b;
    bus.attach(a);
    bus.attach(b);
    bus.add_fault(parse_fault("stuck-dominant:from=100us:to=600us"));
    send(bus, 0, a, frame(0x10, {1, 2, 3, 4, 5, 6, 7, 8}), 0);
    bus.advance_to(5000000);
    EXPECT_FALSE(a.errors.empty());
    EXPECT_FALSE(b.errors.empty());
    // 250 dominant bits: rule 6 adds 8 for each 8 after the flags.
    EXPECT_GE(a.states.size(), 1u);
    EXPECT_EQ(b.received.size(), 1u); // sent again once the bus is free
}

// A node on half the bus's bit rate: its frames reach the others as errors,
// and it cannot receive theirs.  Its own error flags destroy their frames
// until its REC makes it error-passive; then the two good nodes talk.
TEST(CanBus, MismatchedBitRateSeesAndCausesErrors) {
    Bus bus(1000);
    TestNode a, b, slow;
    bus.attach(a);
    bus.attach(b);
    bus.attach(slow, NodeConfig{2000});
    send(bus, 2, slow, frame(0x123, {0xDE, 0xAD}), 0);
    bus.advance_to(300000);
    EXPECT_TRUE(a.received.empty());
    ASSERT_FALSE(a.errors.empty());
    EXPECT_EQ(a.errors[0].second, ErrorType::Stuff);
    EXPECT_FALSE(slow.errors.empty());
    slow.queue.clear();
    bus.advance_to(2000000);
    size_t before = slow.errors.size();
    send(bus, 0, a, frame(0x321, {1, 2, 3}), 2000000);
    bus.advance_to(30000000);
    EXPECT_TRUE(slow.received.empty());
    EXPECT_GT(slow.errors.size(), before + 100);
    ASSERT_FALSE(slow.states.empty());
    EXPECT_EQ(slow.states.back().second.state, ErrorState::Passive);
    ASSERT_EQ(b.received.size(), 1u);
    EXPECT_GT(b.received[0].first, slow.states.back().first);
}

// 0.5 % off: resynchronising on edges (SJW 1/8 bit) keeps the node in
// step, as on a real bus; without resynchronisation it drifts out of the bit.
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
        if (sjw) {
            EXPECT_EQ(b.received.size(), 10u);
            EXPECT_EQ(off.received.size(), 5u);
            EXPECT_TRUE(off.errors.empty());
            EXPECT_TRUE(b.errors.empty());
        } else {
            EXPECT_FALSE(b.errors.empty());
            EXPECT_FALSE(off.errors.empty());
        }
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
        EXPECT_FALSE(s.errors.empty()); // it sees the errors, without flagging them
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
