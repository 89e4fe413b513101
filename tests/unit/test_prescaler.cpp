// The prescaler Timer0, Timer1 and Timer2 share: increments from input
// clocks at a prescale value, by hand arithmetic.
#include "periph/prescaler.h"

#include <gtest/gtest.h>

using namespace pic18;

// Every timer resets with 1:1: each clock is an increment.
TEST(Prescaler, StartsAtOneToOne) {
    Prescaler p;
    EXPECT_EQ(p.count(5), 5u);
    EXPECT_EQ(p.clocks_to(1), 1u);
}

// 1:4: 10 clocks give 2 increments and leave 2 counted; 2 more complete the 3rd.
TEST(Prescaler, CountsOneIncrementPerRatioClocksAndKeepsTheRest) {
    Prescaler p;
    p.set_ratio(4);
    EXPECT_EQ(p.count(10), 2u);
    EXPECT_EQ(p.count(1), 0u);
    EXPECT_EQ(p.count(1), 1u);
    EXPECT_EQ(p.count(0), 0u);
}

// 1:8 with 3 clocks counted: 5 more for the next increment, 8 per one after.
TEST(Prescaler, ClocksToTheNextIncrementsCountWhatIsAlreadyIn) {
    Prescaler p;
    p.set_ratio(8);
    EXPECT_EQ(p.count(3), 0u);
    EXPECT_EQ(p.clocks_to(1), 5u);
    EXPECT_EQ(p.clocks_to(2), 13u);
    EXPECT_EQ(p.count(13), 2u);
}

// 1:16 with 13 counted, then 1:4: 13 mod 4 = 1 kept, so 3 to the next increment.
TEST(Prescaler, NewRatioKeepsTheCountWrapped) {
    Prescaler p;
    p.set_ratio(16);
    EXPECT_EQ(p.count(13), 0u);
    p.set_ratio(4);
    EXPECT_EQ(p.clocks_to(1), 3u);
    EXPECT_EQ(p.count(3), 1u);
}

TEST(Prescaler, ClearDropsTheCountNotTheRatio) {
    Prescaler p;
    p.set_ratio(256);
    EXPECT_EQ(p.count(255), 0u);
    p.clear();
    EXPECT_EQ(p.clocks_to(1), 256u);
    EXPECT_EQ(p.count(256), 1u);
}
