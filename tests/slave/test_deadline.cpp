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

namespace {

// Sensor packet 0 states received in (from, to), the answer's frame being
// at most 2 000 Tcy after the state was read (lowISR's latency and 133 bits).
constexpr uint64_t kAnswerTcy = 2000;
std::vector<uint8_t> states_between(const MasterStandin &m, uint64_t from, uint64_t to) {
    std::vector<uint8_t> out;
    for (const SensorPacket0 &s : m.sensor0())
        if (s.cycle > from + kAnswerTcy && s.cycle < to)
            out.push_back(s.state);
    return out;
}

} // namespace

// BALANCE_EXTRA_US=20000 (F20): the 20 ms of extra work run only in passes
// of the balance controller, so the master brings the overload and takes it
// away.  Polled every 5 ms: deadlineError clear before, set from the end of
// the first late pass, clear again from the end of the first pass after the
// overload, which starts within one period of the last late pass's end.
TEST(SlaveDeadline, DeadlineErrorFollowsAnOverloadThatComesAndGoes) {
    SlaveRig rig(rig_config("slave_balance20000"));
    EdgeRecorder busy(rig.mcu().pin("RB" + std::to_string(PIN_BUSY_BIT)), "busy");
    constexpr uint8_t kLight = ACT0_PWM_ON | ACT0_FILTER_ON | LOCOMOTION_CONTROL;
    MasterStandin &m = rig.master();
    m.actuate(0, 0, kLight, {0, 0, 0});
    rig.run_for_ms(kCalibratedMs);
    uint64_t from = rig.now();
    for (uint8_t control : {kLight, kBalance, kLight})
        for (int k = 0; k < 30; ++k) {
            m.actuate(rig.now(), 0, control, {0, 0, 0});
            rig.run_for_ms(5);
        }
    std::vector<Pulse> passes = pulses_from(busy, from);
    auto late = [](const Pulse &p) { return p.width() > kPeriodTcy; };
    auto first_late = std::find_if(passes.begin(), passes.end(), late);
    auto last_late = std::find_if(passes.rbegin(), passes.rend(), late);
    ASSERT_NE(first_late, passes.end());
    auto after = last_late.base();
    ASSERT_NE(after, passes.end());
    EXPECT_LE(after->rise - last_late->fall, kPeriodTcy);

    std::vector<uint8_t> before = states_between(m, from, first_late->fall);
    std::vector<uint8_t> during = states_between(m, first_late->fall, after->fall);
    std::vector<uint8_t> cleared = states_between(m, after->fall, rig.now());
    EXPECT_GE(before.size(), 20u);
    EXPECT_GE(during.size(), 20u);
    EXPECT_GE(cleared.size(), 20u);
    EXPECT_TRUE(all_have_deadline_error(before, false));
    EXPECT_TRUE(all_have_deadline_error(during, true));
    EXPECT_TRUE(all_have_deadline_error(cleared, false));
    // Regression snapshot (docs/slave-firmware.md, CAN faults): the late
    // passes each run over a period from a rise, so the last one ends some
    // 166 000 Tcy before the second rise after its start, where the light
    // pass starts; both are measured pass lengths.
    EXPECT_EQ(after->fall - last_late->fall, 169394u) << "docs/slave-firmware.md, CAN faults";
}
