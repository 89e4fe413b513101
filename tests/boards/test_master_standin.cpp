// The master stand-in against a scripted CAN peer on a bare bus: actuation
// packets' bytes as protocol.h lays them out, sensor packets decoded, frames
// in queue order and not before their cycle, bad fields refused.
#include "boards/master_standin.h"

#include "protocol.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace pic18;

namespace {

constexpr uint64_t kTcyPs = 100'000; // 40 MHz: 100 ns a cycle
constexpr uint64_t kBitNs = 1000;

// Records what it receives; sends the frames it is given, in order.
struct Peer : can::Controller {
    can::Bus &bus;
    int node;
    std::vector<std::pair<uint64_t, can::Frame>> got;
    std::vector<can::Frame> out;
    explicit Peer(can::Bus &b) : bus(b), node(b.attach(*this)) {}
    void send(const can::Frame &f) {
        out.push_back(f);
        bus.frame_ready(node, bus.now());
    }
    std::optional<can::Frame> next_frame(uint64_t) override {
        if (out.empty())
            return std::nullopt;
        return out.front();
    }
    void on_transmitted(uint64_t, const can::Frame &) override { out.erase(out.begin()); }
    void on_received(uint64_t when, const can::Frame &f) override { got.emplace_back(when, f); }
};

can::Frame frame(uint32_t id, std::array<uint8_t, 8> data, uint8_t dlc = 8) {
    can::Frame f;
    f.id = id;
    f.dlc = dlc;
    f.data = data;
    return f;
}

struct Bench {
    can::Bus bus{kBitNs};
    MasterStandin master{bus, kTcyPs};
    Peer peer{bus};
};

} // namespace

TEST(MasterStandin, ActuationPacketZeroBytes) {
    Bench b;
    b.master.actuate(0, 3, ACT0_PWM_ON | LOCOMOTION_CONTROL, {-90, 0, 45}, {50, 0, 255});
    b.bus.advance_to(1'000'000);
    ASSERT_EQ(b.peer.got.size(), 1u);
    const can::Frame &f = b.peer.got[0].second;
    EXPECT_EQ(f.id, 0x103u);
    EXPECT_FALSE(f.extended);
    EXPECT_EQ(f.dlc, 8);
    EXPECT_EQ(f.data, (std::array<uint8_t, 8>{0x05, 0xA6, 0x00, 45, 50, 0, 255, 0}));
    EXPECT_EQ(b.master.sent_frames(), 1);
}

TEST(MasterStandin, ActuationPacketOneBytesAndSequenceNumbers) {
    Bench b;
    b.master.actuate(0, 0, 0, {0, 0, 0});
    b.master.set_param(0, 7, PARAM_KP, {16, 32, 255});
    b.bus.advance_to(1'000'000);
    ASSERT_EQ(b.peer.got.size(), 2u);
    EXPECT_EQ(b.peer.got[0].second.data[ACT0_SEQ], 0);
    const can::Frame &f = b.peer.got[1].second;
    EXPECT_EQ(f.id, 0x10Fu);
    EXPECT_EQ(f.data, (std::array<uint8_t, 8>{PARAM_KP, 16, 32, 255, 0, 0, 0, 1}));
}

// One frame on the bus: SOF at the queued cycle at the earliest, and the
// next one only after it.
TEST(MasterStandin, FramesGoInQueueOrderFromTheirCycle) {
    Bench b;
    b.master.actuate(5000, 1, 0, {1, 1, 1});
    b.master.actuate(0, 2, 0, {2, 2, 2});
    b.bus.advance_to(1'000'000);
    ASSERT_EQ(b.peer.got.size(), 2u);
    EXPECT_EQ(b.peer.got[0].second.id, static_cast<uint32_t>(PROTO_ID(PROTO_KIND_ACT0, 1)));
    EXPECT_EQ(b.peer.got[1].second.id, static_cast<uint32_t>(PROTO_ID(PROTO_KIND_ACT0, 2)));
    int bits = can::frame_length_bits(b.peer.got[0].second);
    // Received at the 6th EOF bit: one bit before the frame's end.
    EXPECT_GE(b.peer.got[0].first, 500'000u + (bits - 2) * kBitNs);
    EXPECT_GT(b.peer.got[1].first, b.peer.got[0].first + 100 * kBitNs);
}

// Queued ahead: when the first frame is done the next one is not due yet;
// the bus asks again at its cycle (a node's later request is kept, not
// absorbed into the earlier one it still had).
TEST(MasterStandin, FramesQueuedAheadGoAtTheirCycles) {
    Bench b;
    for (uint64_t cycle : {0, 20'000, 40'000, 60'000, 80'000})
        b.master.actuate(cycle, 1, 0, {1, 1, 1});
    b.bus.advance_to(10'000'000);
    ASSERT_EQ(b.peer.got.size(), 5u) << "every frame queued ahead is sent (decisions C19)";
    for (std::size_t i = 1; i < 5; ++i) {
        EXPECT_GT(b.peer.got[i].first, i * 2'000'000u);
        EXPECT_LT(b.peer.got[i].first, i * 2'000'000u + 200'000u);
    }
    EXPECT_EQ(b.master.sent_frames(), 5);
}

TEST(MasterStandin, DecodesSensorPackets) {
    Bench b;
    b.peer.send(frame(PROTO_ID(PROTO_KIND_SENS0, 4), {STATE_PWM | STATE_CALIBRATED, 0xF6, 20, 0x80, 0, 55, 100, 9}));
    b.peer.send(frame(PROTO_ID(PROTO_KIND_SENS1, 4), {0xFF, 2, 0, 128, 0, 255, 7, 10}));
    b.bus.advance_to(1'000'000);
    ASSERT_EQ(b.master.sensor0().size(), 1u);
    SensorPacket0 s0 = *b.master.last_sensor0(4);
    EXPECT_EQ(s0.scu, 4);
    EXPECT_EQ(s0.state, STATE_PWM | STATE_CALIBRATED);
    EXPECT_EQ(s0.position_deg, (std::array<int, 3>{-10, 20, -128}));
    EXPECT_EQ(s0.current, (std::array<int, 3>{0, 55, 100}));
    EXPECT_EQ(s0.seq, 9);
    EXPECT_GT(s0.cycle, 0u);
    SensorPacket1 s1 = *b.master.last_sensor1(4);
    EXPECT_EQ(s1.velocity_deg_s, (std::array<int, 3>{-5, 10, 0}));
    EXPECT_EQ(s1.special, (std::array<int, 4>{128, 0, 255, 7}));
    EXPECT_EQ(s1.seq, 10);
    EXPECT_GT(s1.cycle, s0.cycle);
    EXPECT_FALSE(b.master.last_sensor0(3));
    EXPECT_EQ(b.master.unexpected_frames(), 0);
}

// Cycles count from the bus's 0; a frame sent at once ends its receivers'
// part in its last two bits (the valid instant is the 6th of 7 EOF bits).
TEST(MasterStandin, SensorPacketCycleIsTheFramesEnd) {
    Bench b;
    can::Frame f = frame(PROTO_ID(PROTO_KIND_SENS0, 0), {});
    b.peer.send(f);
    b.bus.advance_to(1'000'000);
    ASSERT_EQ(b.master.sensor0().size(), 1u);
    uint64_t bits = static_cast<uint64_t>(can::frame_length_bits(f));
    uint64_t cycles_per_bit = kBitNs * 1000 / kTcyPs;
    EXPECT_GE(b.master.sensor0()[0].cycle, (bits - 2) * cycles_per_bit);
    EXPECT_LE(b.master.sensor0()[0].cycle, bits * cycles_per_bit);
}

TEST(MasterStandin, OtherFramesAreCountedAsUnexpected) {
    Bench b;
    b.peer.send(frame(PROTO_ID(PROTO_KIND_SENS0, 1), {}, 7)); // short
    b.peer.send(frame(0x080, {}));                            // not the protocol's
    b.peer.send(frame(PROTO_ID(PROTO_KIND_ACT0, 1), {}));     // another master's
    b.bus.advance_to(1'000'000);
    EXPECT_EQ(b.master.unexpected_frames(), 3);
    EXPECT_TRUE(b.master.sensor0().empty());
}

TEST(MasterStandin, RefusesFieldsThatDoNotFit) {
    Bench b;
    EXPECT_THROW(b.master.actuate(0, 8, 0, {0, 0, 0}), std::invalid_argument);
    EXPECT_THROW(b.master.actuate(0, 0, 0, {128, 0, 0}), std::invalid_argument);
    EXPECT_THROW(b.master.actuate(0, 0, 0, {0, 0, 0}, {0, 256, 0}), std::invalid_argument);
    EXPECT_THROW(b.master.set_param(0, 0, PARAM_KP, {-1, 0, 0}), std::invalid_argument);
    b.bus.advance_to(1'000'000);
    EXPECT_EQ(b.master.sent_frames(), 0);
}
