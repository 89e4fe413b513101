// Timer0 driven by real firmware: periods and buffering measured from pin
// edges and SFR accesses, in cycles.
#include "fil_support.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pic18;
using namespace pic18::test;

namespace {

void expect_half_period(const char *fw, uint64_t prescale) {
    Mcu m(config(), firmware(fw));
    EdgeRecorder rc0(m.pin("RC0"), "RC0");
    m.run_until(40 * 256 * prescale);
    auto halves = rc0.intervals_between_edges();
    ASSERT_GE(halves.size(), 30u) << fw;
    for (uint64_t h : halves)
        ASSERT_EQ(h, 256 * prescale) << fw;
    EXPECT_EQ(m.irq().lost(Irq::TMR0), 0u);
}

} // namespace

TEST(Timer0Firmware, ToggleHalfPeriodIs256TimesPrescale) {
    expect_half_period("t0_toggle", 1);
    expect_half_period("t0_toggle_ps4", 4);
    expect_half_period("t0_toggle_ps256", 256);
}

TEST(Timer0Firmware, BusyMainLoopKeepsThePeriod) { expect_half_period("t0_busy", 1); }

TEST(Timer0Firmware, PolledFlagWithoutInterrupts) {
    Mcu m(config(), firmware("t0_poll"));
    EdgeRecorder rc0(m.pin("RC0"), "RC0"), rc1(m.pin("RC1"), "RC1");
    m.run_until(100 * 1024);
    // Polling sees the flag at the first loop iteration after the overflow,
    // so each edge lags its overflow (every 256 x 1:4 Tcy) by less than one
    // iteration of the poll loop, and the lag never accumulates.
    std::vector<uint64_t> edges;
    for (const Edge &e : rc0.edges())
        edges.push_back(e.cycle);
    ASSERT_GE(edges.size(), 90u);
    uint64_t first = edges.front();
    uint64_t worst = 0;
    for (std::size_t i = 0; i < edges.size(); ++i) {
        uint64_t ideal = first + 1024 * i;
        ASSERT_GE(edges[i], ideal - std::min<uint64_t>(ideal, 16)) << "edge " << i;
        worst = std::max(worst, edges[i] > ideal ? edges[i] - ideal : ideal - edges[i]);
    }
    EXPECT_LT(worst, 16u) << "poll jitter beyond one loop iteration";
    for (std::size_t i = 0; i < rc1.edges().size(); ++i) // every third tick
        EXPECT_NEAR(static_cast<double>(rc1.edges()[i].cycle), static_cast<double>(edges[3 * i + 2]), 40.0);
}

// TMR0H is only a buffer: reading TMR0L latches the high byte, so a 16-bit
// read across a low-byte rollover is coherent.
TEST(Timer0Firmware, SixteenBitReadAndWriteBuffering) {
    Mcu m(config(), firmware("t0_16bit"));
    std::vector<TracedAccess> log;
    trace(m, log);
    m.run_until(2000);
    auto at = [&](uint16_t addr, bool write) {
        auto it = std::find_if(log.begin(), log.end(),
                               [&](const TracedAccess &t) { return t.access.addr == addr && t.access.write == write; });
        EXPECT_NE(it, log.end());
        return *it;
    };
    TracedAccess wl = at(sfr::TMR0L, true), rl = at(sfr::TMR0L, false), rh = at(sfr::TMR0H, false);
    EXPECT_EQ(at(sfr::TMR0H, true).access.value, 0x12);
    EXPECT_LT(at(sfr::TMR0H, true).cycle, wl.cycle); // high byte written first
    EXPECT_LT(rl.cycle, rh.cycle);                   // low byte read first
    uint16_t read = static_cast<uint16_t>(rh.access.value << 8 | rl.access.value);
    uint16_t expected = static_cast<uint16_t>(0x12F0 + (rl.cycle - wl.cycle - Timer0::kWriteInhibit));
    EXPECT_EQ(read, expected);
    EXPECT_GE(read, 0x1300) << "the read should straddle the low-byte rollover";
    EXPECT_EQ(m.bus().get(sfr::LATB), rl.access.value);
    EXPECT_EQ(m.bus().get(sfr::LATC), rh.access.value);
}
