// The main loop's work per period against the 20 ms period
// (docs/slave-firmware.md, F10-F11): RB0 high while it works, and
// deadlineError in sensor packet 0's state.
#include "slave_support.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pic18;
using namespace pic18::test;

namespace {

struct LoopRun {
    uint64_t worst_busy, best_busy;
    std::vector<uint8_t> states; // sensor packet 0 states after calibration
};

LoopRun run_loop(const std::string &firmware, uint8_t control) {
    SlaveRig rig(rig_config(firmware));
    EdgeRecorder busy(rig.mcu().pin("RB" + std::to_string(PIN_BUSY_BIT)), "busy");
    rig.master().actuate(0, 0, control, {0, 0, 0});
    rig.run_for_ms(kCalibratedMs + 200);
    uint64_t from = rig.now();
    LoopRun r{0, ~0ull, {}};
    for (int k = 0; k < 10; ++k) {
        rig.master().actuate(rig.now(), 0, control, {k % 2 ? 20 : -20, 10, 0}, {5, 5, 0});
        rig.run_for_ms(60);
        auto s0 = rig.master().last_sensor0(0);
        if (s0)
            r.states.push_back(s0->state);
    }
    for (const Pulse &p : pulses_from(busy, from)) {
        r.worst_busy = std::max(r.worst_busy, p.width());
        r.best_busy = std::min(r.best_busy, p.width());
    }
    return r;
}

// The heaviest controller (Jacobian balance) with trajectories running;
// the busy time includes the interrupts that fall inside it, as a scope on
// RB0 shows it.
constexpr uint8_t kBalance = ACT0_PWM_ON | ACT0_FILTER_ON | BALANCE_CONTROL;

bool all_have_deadline_error(const std::vector<uint8_t> &states, bool set) {
    return std::all_of(states.begin(), states.end(),
                       [set](uint8_t s) { return ((s & STATE_DEADLINE_ERROR) != 0) == set; });
}

} // namespace

TEST(SlaveDeadline, NominalWorkFitsThePeriodAndLeavesDeadlineErrorClear) {
    LoopRun r = run_loop("slave_nominal", kBalance);
    ASSERT_EQ(r.states.size(), 10u);
    EXPECT_LT(r.worst_busy, kPeriodTcy / 4) << "under 5 ms of the 20";
    EXPECT_TRUE(all_have_deadline_error(r.states, false));
    RecordProperty("nominal_busy_tcy", std::to_string(r.best_busy) + ".." + std::to_string(r.worst_busy));
}

// 15 ms of nops on top: 17-19 ms with the interrupts, still in time.
TEST(SlaveDeadline, HeavyWorkThatStillFitsLeavesDeadlineErrorClear) {
    LoopRun r = run_loop("slave_extra15000", kBalance);
    ASSERT_EQ(r.states.size(), 10u);
    EXPECT_GT(r.best_busy, 150000u);
    EXPECT_LT(r.worst_busy, kPeriodTcy);
    EXPECT_TRUE(all_have_deadline_error(r.states, false));
    RecordProperty("extra15000_busy_tcy", std::to_string(r.best_busy) + ".." + std::to_string(r.worst_busy));
}

// 20 ms of nops: every pass overruns the period, and every sensor packet 0
// says so.
TEST(SlaveDeadline, OverloadSetsDeadlineError) {
    LoopRun r = run_loop("slave_extra20000", kBalance);
    ASSERT_EQ(r.states.size(), 10u);
    EXPECT_GT(r.best_busy, kPeriodTcy);
    EXPECT_TRUE(all_have_deadline_error(r.states, true));
    RecordProperty("extra20000_busy_tcy", std::to_string(r.best_busy) + ".." + std::to_string(r.worst_busy));
}
