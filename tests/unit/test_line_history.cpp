// The line history the USART's receiver and the serial line's far end read
// their samples from: a sample sees the level just before its cycle.
#include "kernel/line_history.h"

#include <gtest/gtest.h>

using namespace pic18;

// A line that never changed reads low, as an undriven pin does.
TEST(LineHistory, StartsLow) {
    LineHistory h;
    EXPECT_FALSE(h.before(0));
    EXPECT_FALSE(h.before(1000));
}

// A change at 10 is seen from 11 on, not by a sample at 10 itself.
TEST(LineHistory, ASampleDoesNotSeeAChangeAtItsOwnCycle) {
    LineHistory h;
    h.change(10, true);
    h.change(20, false);
    EXPECT_FALSE(h.before(10));
    EXPECT_TRUE(h.before(11));
    EXPECT_TRUE(h.before(20));
    EXPECT_FALSE(h.before(21));
}

// Two changes in one cycle: samples after it see the last.
TEST(LineHistory, TheLastChangeOfACycleHolds) {
    LineHistory h;
    h.change(5, true);
    h.change(5, false);
    h.change(5, true);
    EXPECT_FALSE(h.before(5));
    EXPECT_TRUE(h.before(6));
}

// Forgetting keeps what later samples see: the level reached before the cut
// and every change from the cut on.
TEST(LineHistory, ForgettingKeepsWhatLaterSamplesSee) {
    LineHistory h;
    h.change(10, true);
    h.change(20, false);
    h.change(30, true);
    h.forget_before(25);
    EXPECT_FALSE(h.before(25));
    EXPECT_FALSE(h.before(30));
    EXPECT_TRUE(h.before(31));
    h.forget_before(30);
    EXPECT_FALSE(h.before(30));
    EXPECT_TRUE(h.before(31));
    h.forget_before(100);
    EXPECT_TRUE(h.before(100));
}
