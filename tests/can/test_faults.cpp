#include "can/faults.h"

#include <gtest/gtest.h>

using namespace can;

TEST(CanFaultSpec, Durations) {
    EXPECT_EQ(parse_duration_ns("1.5ms"), 1500000u);
    EXPECT_EQ(parse_duration_ns("250us"), 250000u);
    EXPECT_EQ(parse_duration_ns("2s"), 2000000000u);
    EXPECT_EQ(parse_duration_ns("7ns"), 7u);
    EXPECT_EQ(parse_duration_ns("0.000001s"), 1000u);
    EXPECT_FALSE(parse_duration_ns("1.5"));
    EXPECT_FALSE(parse_duration_ns("1.5ns")); // finer than a nanosecond
    EXPECT_FALSE(parse_duration_ns("ms"));
    EXPECT_FALSE(parse_duration_ns("-1ms"));
    EXPECT_FALSE(parse_duration_ns("1.ms"));
}

TEST(CanFaultSpec, GoodSpecs) {
    auto a = std::get<BitFlipAt>(parse_fault("bitflip@t=1.5ms"));
    EXPECT_EQ(a.at, 1500000u);
    EXPECT_EQ(a.node, kAllNodes);
    auto a2 = std::get<BitFlipAt>(parse_fault("bitflip:t=10us:node=2"));
    EXPECT_EQ(a2.node, 2);
    auto r = std::get<BitFlipRate>(parse_fault("bitflip:p=1e-4:seed=7"));
    EXPECT_EQ(r.seed, 7u);
    EXPECT_EQ(r.threshold, static_cast<uint64_t>(1e-4 * 18446744073709551616.0));
    EXPECT_EQ(std::get<BitFlipRate>(parse_fault("bitflip:p=1:seed=1")).threshold, UINT64_MAX);
    auto d = std::get<Disconnect>(parse_fault("disconnect:node=2:from=10ms:to=20ms"));
    EXPECT_EQ(d.node, 2);
    EXPECT_EQ(d.from, 10000000u);
    EXPECT_EQ(d.to, 20000000u);
    EXPECT_EQ(std::get<Disconnect>(parse_fault("disconnect:node=0:from=1ms")).to, kForever);
    auto n = std::get<NoAck>(parse_fault("noack:from=1ms:to=2ms"));
    EXPECT_EQ(n.to, 2000000u);
    EXPECT_EQ(std::get<NoAck>(parse_fault("noack")).from, 0u);
    auto b = std::get<Babble>(parse_fault("babble:node=1:id=0x7FF"));
    EXPECT_EQ(b.frame.id, 0x7FFu);
    EXPECT_EQ(b.frame.dlc, 0);
    auto b2 = std::get<Babble>(parse_fault("babble:node=1:id=0x1234567:ext=1:data=DEADBEEF"));
    EXPECT_TRUE(b2.frame.extended);
    EXPECT_EQ(b2.frame.dlc, 4);
    EXPECT_EQ(b2.frame.data[3], 0xEF);
    auto b3 = std::get<Babble>(parse_fault("babble:node=0:id=5:rtr=1:dlc=2"));
    EXPECT_TRUE(b3.frame.remote);
    EXPECT_EQ(b3.frame.dlc, 2);
    auto s = std::get<StuckDominant>(parse_fault("stuck-dominant:from=5ms:to=6ms"));
    EXPECT_EQ(s.from, 5000000u);
}

namespace {
std::string error_of(const std::string &spec) {
    try {
        parse_fault(spec);
    } catch (const FaultSpecError &e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(CanFaultSpec, BadSpecsSayWhyOnOneLine) {
    EXPECT_EQ(error_of("flip@t=1ms"),
              "bad CAN fault \"flip@t=1ms\": unknown kind 'flip' (expected bitflip, disconnect, noack, babble, "
              "stuck-dominant)");
    EXPECT_EQ(error_of("bitflip"), "bad CAN fault \"bitflip\": missing t= or p=");
    EXPECT_EQ(error_of("bitflip:t=1ms:p=0.1"), "bad CAN fault \"bitflip:t=1ms:p=0.1\": give t= or p=, not both");
    EXPECT_EQ(error_of("bitflip:p=0.1"), "bad CAN fault \"bitflip:p=0.1\": missing seed=");
    EXPECT_EQ(error_of("bitflip:p=2:seed=1"),
              "bad CAN fault \"bitflip:p=2:seed=1\": p=2 must be a probability in (0, 1]");
    EXPECT_EQ(error_of("bitflip:t=1.5"),
              "bad CAN fault \"bitflip:t=1.5\": t=1.5 is not a time (e.g. 250us, 1.5ms, 2s)");
    EXPECT_EQ(error_of("bitflip:t=1ms:seed=3"),
              "bad CAN fault \"bitflip:t=1ms:seed=3\": seed=, from= and to= go with p=, not t=");
    EXPECT_EQ(error_of("disconnect:from=1ms"), "bad CAN fault \"disconnect:from=1ms\": missing node=");
    EXPECT_EQ(error_of("disconnect:node=x:from=1ms"),
              "bad CAN fault \"disconnect:node=x:from=1ms\": node=x is not a number");
    EXPECT_EQ(error_of("disconnect:node=1:from=2ms:to=1ms"),
              "bad CAN fault \"disconnect:node=1:from=2ms:to=1ms\": to= must be later than from=");
    EXPECT_EQ(error_of("noack:at=1ms"), "bad CAN fault \"noack:at=1ms\": unknown key 'at' (expected from, to)");
    EXPECT_EQ(error_of("noack:from=1ms:from=2ms"), "bad CAN fault \"noack:from=1ms:from=2ms\": key 'from' given twice");
    EXPECT_EQ(error_of("noack:from"), "bad CAN fault \"noack:from\": expected key=value, got 'from'");
    EXPECT_EQ(error_of("babble:node=1:id=0x800"),
              "bad CAN fault \"babble:node=1:id=0x800\": id=0x800 exceeds 11 bits (add ext=1)");
    EXPECT_EQ(error_of("babble:node=1:id=1:data=ABC"),
              "bad CAN fault \"babble:node=1:id=1:data=ABC\": data=ABC must be 0 to 8 bytes of hex digits");
    EXPECT_EQ(error_of("babble:node=1:id=1:rtr=1:data=AB"),
              "bad CAN fault \"babble:node=1:id=1:rtr=1:data=AB\": a remote frame (rtr=1) carries no data=");
    EXPECT_EQ(error_of("babble:node=1:id=1:ext=yes"),
              "bad CAN fault \"babble:node=1:id=1:ext=yes\": ext=yes must be 0 or 1");
    EXPECT_EQ(error_of("stuck-dominant:from=1ms"), "bad CAN fault \"stuck-dominant:from=1ms\": missing to=");
}
