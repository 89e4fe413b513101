// BlockBalance: the split of a System's MCUs into blocks of consecutive
// MCUs, one per host thread, and how it follows the measured host time.
#include "mcu/block_balance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

using namespace pic18;

namespace {

using Sizes = std::vector<std::size_t>;

bool run_epoch(BlockBalance &b, const std::vector<uint64_t> &finish, const std::vector<uint64_t> &busy,
               uint64_t seen_done) {
    bool moved = false;
    for (unsigned w = 0; w < BlockBalance::kEpoch; ++w)
        moved = b.add(finish, busy, seen_done);
    return moved;
}

// A whole epoch of windows alike on the threads: each block finishing at
// `finish` after the window's start, having run for `busy`; the caller sees
// them all done at the last finish, or at `seen_done`.  A trial of the
// caller alone due first is played out, slower: all the blocks one after
// the other.
bool epoch(BlockBalance &b, const std::vector<uint64_t> &finish, const std::vector<uint64_t> &busy,
           uint64_t seen_done = 0) {
    if (b.alone()) {
        std::vector<uint64_t> ends(busy.size());
        std::partial_sum(busy.begin(), busy.end(), ends.begin());
        run_epoch(b, ends, busy, ends.back());
    }
    EXPECT_FALSE(b.alone());
    return run_epoch(b, finish, busy, std::max(seen_done, *std::max_element(finish.begin(), finish.end())));
}

} // namespace

TEST(BlockBalance, StartsBalancedByCount) {
    EXPECT_EQ(BlockBalance(9, 1).begins(), (Sizes{0, 9}));
    EXPECT_EQ(BlockBalance(9, 2).begins(), (Sizes{0, 4, 9}));
    EXPECT_EQ(BlockBalance(9, 3).begins(), (Sizes{0, 3, 6, 9}));
    EXPECT_EQ(BlockBalance(3, 3).begins(), (Sizes{0, 1, 2, 3}));
    EXPECT_EQ(BlockBalance(0, 1).begins(), (Sizes{0, 0})); // a System with no MCU yet
}

// The robot on two threads: the master and three units, then five units.
// The second block ends 1 000 ticks after the first; its MCUs take 600
// each, so the difference is over 1.5 of them (900) and one moves over,
// once the epoch is complete.
TEST(BlockBalance, TheSlowerBlockGivesOneMcuAfterAnEpoch) {
    BlockBalance b(9, 2);
    for (unsigned w = 0; w + 1 < BlockBalance::kEpoch; ++w)
        ASSERT_FALSE(b.add({2000, 3000}, {2000, 3000}, 3000));
    EXPECT_EQ(b.begins(), (Sizes{0, 4, 9}));
    EXPECT_TRUE(b.add({2000, 3000}, {2000, 3000}, 3000));
    EXPECT_EQ(b.begins(), (Sizes{0, 5, 9}));
    // Now 2 600 against 2 400: balanced within 1.5 MCUs, so it stays.
    EXPECT_FALSE(epoch(b, {2600, 2400}, {2600, 2400}));
    EXPECT_EQ(b.begins(), (Sizes{0, 5, 9}));
    // The first block slower (a thread on a busier core): it gives its last MCU back.
    EXPECT_TRUE(epoch(b, {4000, 2400}, {4000, 2400}));
    EXPECT_EQ(b.begins(), (Sizes{0, 4, 9}));
}

// 800 ticks apart with MCUs of 600: under 1.5 MCUs (900), so the split
// stays.  Moving one would leave them 400 apart the other way, and a split
// that moved on less could swing back and forth between epochs.
TEST(BlockBalance, DifferencesUnderOneAndAHalfMcusStay) {
    BlockBalance b(9, 2);
    EXPECT_FALSE(epoch(b, {2200, 3000}, {2200, 3000}));
    EXPECT_EQ(b.begins(), (Sizes{0, 4, 9}));
    EXPECT_FALSE(epoch(b, {3000, 3000}, {3000, 3000}));
    EXPECT_EQ(b.begins(), (Sizes{0, 4, 9}));
}

// What counts is when a block finishes, which for a worker includes
// waking up: the same work, finished later, is the slower block.
TEST(BlockBalance, TheFinishNotTheWorkDecides) {
    BlockBalance b(9, 2);
    EXPECT_TRUE(epoch(b, {2400, 4000}, {2400, 3000}));
    EXPECT_EQ(b.begins(), (Sizes{0, 5, 9}));
}

// The worker's block finishes 200 after the caller's, but the caller sees
// it done 900 later still: 1 100 in all, over 1.5 of its MCUs (5 x 500).
// Seen at once, the 200 would not have moved anything.
TEST(BlockBalance, AFinishSeenLateCountsAsLate) {
    BlockBalance late(9, 2), prompt(9, 2);
    EXPECT_TRUE(epoch(late, {2600, 2800}, {2600, 2500}, 3700));
    EXPECT_EQ(late.begins(), (Sizes{0, 5, 9}));
    EXPECT_FALSE(epoch(prompt, {2600, 2800}, {2600, 2500}));
    EXPECT_EQ(prompt.begins(), (Sizes{0, 4, 9}));
}

// Three blocks: the slowest gives to whichever neighbour finished first.
TEST(BlockBalance, TheSlowestGivesToItsFasterNeighbour) {
    BlockBalance b(9, 3);
    EXPECT_TRUE(epoch(b, {1000, 3000, 2000}, {1000, 3000, 2000}));
    EXPECT_EQ(b.begins(), (Sizes{0, 4, 6, 9}));
    BlockBalance c(9, 3);
    EXPECT_TRUE(epoch(c, {2000, 3000, 1000}, {2000, 3000, 1000}));
    EXPECT_EQ(c.begins(), (Sizes{0, 3, 5, 9}));
}

// A block of one MCU keeps it, however slow.
TEST(BlockBalance, NoBlockIsLeftEmpty) {
    BlockBalance b(2, 2);
    EXPECT_FALSE(epoch(b, {100, 5000}, {100, 5000}));
    EXPECT_EQ(b.begins(), (Sizes{0, 1, 2}));
}

TEST(BlockBalance, SplitsThatDoNotFitAreRefused) {
    EXPECT_THROW(BlockBalance(3, 0), std::invalid_argument);
    EXPECT_THROW(BlockBalance(3, 4), std::invalid_argument);
    BlockBalance b(9, 2);
    EXPECT_THROW(b.set_begins({0, 9, 9}), std::invalid_argument);
    EXPECT_THROW(b.set_begins({0, 4, 8}), std::invalid_argument);
    EXPECT_THROW(b.set_begins({0, 3, 6, 9}), std::invalid_argument);
    b.set_begins({0, 8, 9});
    EXPECT_EQ(b.begins(), (Sizes{0, 8, 9}));
}

// Windows that take longer on the threads than on the caller alone (too
// little work in each for the hand-over between threads): after the first
// epoch on the threads the caller tries alone, is faster, and stays so for
// kStay more epochs; then the threads get another trial, lose it, and the
// caller goes on alone.  The split does not move while the caller runs alone.
TEST(BlockBalance, TheCallerRunsAloneWhenThatIsFaster) {
    BlockBalance b(9, 2);
    EXPECT_FALSE(b.alone());
    run_epoch(b, {1000, 1000}, {1000, 1000}, 3000);
    EXPECT_TRUE(b.alone()); // the trial
    run_epoch(b, {1000, 2000}, {1000, 1000}, 2000);
    for (unsigned e = 1; e < BlockBalance::kStay; ++e) {
        EXPECT_TRUE(b.alone()) << e;
        EXPECT_FALSE(run_epoch(b, {1000, 6000}, {1000, 5000}, 2000)) << e;
    }
    EXPECT_TRUE(b.alone());
    run_epoch(b, {1000, 2000}, {1000, 1000}, 2000);
    EXPECT_FALSE(b.alone()); // the threads' trial
    run_epoch(b, {1000, 1000}, {1000, 1000}, 3000);
    EXPECT_TRUE(b.alone());
    EXPECT_EQ(b.begins(), (Sizes{0, 4, 9}));
}

// The other way round: the trial alone is slower, and the threads stay for
// kStay epochs before the next trial.
TEST(BlockBalance, TheThreadsStayWhenTheyAreFaster) {
    BlockBalance b(9, 2);
    run_epoch(b, {2000, 2000}, {2000, 2000}, 2000);
    ASSERT_TRUE(b.alone());
    run_epoch(b, {2000, 4000}, {2000, 2000}, 4000);
    for (unsigned e = 0; e < BlockBalance::kStay; ++e) {
        EXPECT_FALSE(b.alone()) << e;
        run_epoch(b, {2000, 2000}, {2000, 2000}, 2000);
    }
    EXPECT_TRUE(b.alone()); // the next trial
}
