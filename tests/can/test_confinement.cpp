#include "can/confinement.h"

#include <gtest/gtest.h>

using namespace can;

TEST(CanConfinement, ThresholdsWarningPassiveBusOff) {
    ErrorCounters c;
    for (int i = 0; i < 11; ++i)
        EXPECT_FALSE(c.transmit_error()); // 88
    EXPECT_TRUE(c.transmit_error());      // 96
    EXPECT_EQ(c.state(), ErrorState::Warning);
    for (int i = 0; i < 3; ++i)
        c.transmit_error();
    EXPECT_EQ(c.counters().tec, 120);
    EXPECT_TRUE(c.transmit_error()); // 128
    EXPECT_EQ(c.state(), ErrorState::Passive);
    for (int i = 0; i < 15; ++i)
        c.transmit_error();
    EXPECT_EQ(c.counters().tec, 248);
    EXPECT_TRUE(c.transmit_error());
    EXPECT_EQ(c.state(), ErrorState::BusOff);
    EXPECT_FALSE(c.transmit_success()); // bus-off is left only by recovery
    EXPECT_TRUE(c.recover_from_bus_off());
    EXPECT_EQ(c.counters(), Counters{});
}

TEST(CanConfinement, ReceiveCountersNeverCauseBusOff) {
    ErrorCounters c;
    for (int i = 0; i < 40; ++i)
        c.receive_error_severe();
    EXPECT_EQ(c.counters().rec, 255);
    EXPECT_EQ(c.state(), ErrorState::Passive);
    // Rule 8: a successful reception above 127 brings REC to 127 (decisions C5).
    EXPECT_TRUE(c.receive_success());
    EXPECT_EQ(c.counters().rec, 127);
    EXPECT_EQ(c.state(), ErrorState::Warning);
}

TEST(CanConfinement, SuccessDecrementsToZero) {
    ErrorCounters c;
    c.receive_error();
    c.transmit_error();
    c.receive_success();
    c.receive_success();
    for (int i = 0; i < 9; ++i)
        c.transmit_success();
    EXPECT_EQ(c.counters().rec, 0);
    EXPECT_EQ(c.counters().tec, 0);
}

// The thresholds are inclusive on the way up and exclusive on the way down:
// error-warning while TEC >= 96, so 95 (96 and a success) is error-active;
// error-passive while TEC >= 128, so one success from 128 (127) is back to
// error-active (error-warning); bus-off at TEC >= 256, so 255 (248, a
// success, an error) is still error-passive.  REC likewise at 96.
TEST(CanConfinement, ThresholdsHoldOnTheWayDown) {
    ErrorCounters c;
    for (int i = 0; i < 12; ++i)
        c.transmit_error();
    EXPECT_EQ(c.state(), ErrorState::Warning);
    EXPECT_TRUE(c.transmit_success());
    EXPECT_EQ(c.counters(), (Counters{95, 0, ErrorState::Active}));
    c = ErrorCounters{};
    for (int i = 0; i < 16; ++i)
        c.transmit_error();
    EXPECT_EQ(c.state(), ErrorState::Passive);
    EXPECT_TRUE(c.transmit_success());
    EXPECT_EQ(c.counters(), (Counters{127, 0, ErrorState::Warning}));
    for (int i = 0; i < 16; ++i)
        c.transmit_error();
    EXPECT_EQ(c.counters().tec, 255);
    EXPECT_EQ(c.state(), ErrorState::Passive);
    EXPECT_TRUE(c.transmit_error());
    EXPECT_EQ(c.state(), ErrorState::BusOff);
    ErrorCounters r;
    for (int i = 0; i < 95; ++i)
        r.receive_error();
    EXPECT_EQ(r.state(), ErrorState::Active);
    EXPECT_TRUE(r.receive_error()); // 96
    EXPECT_EQ(r.state(), ErrorState::Warning);
    EXPECT_TRUE(r.receive_success()); // 95
    EXPECT_EQ(r.state(), ErrorState::Active);
}
