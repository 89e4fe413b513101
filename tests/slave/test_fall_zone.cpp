// The fall zone's Timer2 step handler against its step (docs/slave-firmware.md,
// F4, F12): its worst-case cycles at the nominal 56 Tcy, and firmware
// variants with shorter steps that lose interrupts and stretch the pulses.
#include "slave_support.h"

#include "pic18/sfr_map.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pic18;
using namespace pic18::test;

// Decision T1, from the datasheet: the instruction in progress (1 Tcy) and
// the 2-cycle forced call to the vector; not the model's own constant.
constexpr uint64_t kDatasheetLatencyTcy = 3;

namespace {

// The cycle of each zone-start TMR2 write (T2CON set to 1:1 just before):
// the steps' time origin, the first step interrupt one step later.
std::vector<uint64_t> &trace_step_origins(SlaveRig &rig, std::vector<uint64_t> &origins) {
    auto stepping = std::make_shared<bool>(false);
    Mcu &m = rig.mcu();
    m.bus().set_tracer([&m, &origins, stepping](const SfrAccess &a) {
        if (!a.write)
            return;
        if (a.addr == sfr::T2CON)
            *stepping = a.value == 0x04;
        else if (a.addr == sfr::TMR2 && *stepping)
            origins.push_back(m.now());
    });
    return origins;
}

// Cycles of each step handler (vector entry to RETFIE) of one pulse phase,
// from the high vector's statistics over windows that each end just before
// a step interrupt: a window holding one completed ISR gives its cycles.
std::vector<uint64_t> step_handler_cycles(SlaveRig &rig, uint64_t origin, uint64_t step, int steps) {
    std::vector<uint64_t> out;
    const IsrStats &st = rig.mcu().irq().stats(Vector::High);
    rig.run_until(origin + step - 1);
    for (int k = 0; k < steps; ++k) {
        uint64_t count = st.count, total = st.total_cycles;
        rig.run_until(origin + step * static_cast<uint64_t>(k + 2) - 1);
        if (st.count == count + 1)
            out.push_back(st.total_cycles - total);
    }
    return out;
}

} // namespace

TEST(SlaveFallZone, StepHandlerFitsTheNominalStep) {
    SlaveRig rig(rig_config("slave_nominal"));
    rig.master().actuate(0, 0, kOpenLoop, {-30, -30, 45}); // two outputs fall at one step
    rig.run_for_ms(200);
    std::vector<uint64_t> origins;
    trace_step_origins(rig, origins);
    rig.run_for_ms(20);
    ASSERT_EQ(origins.size(), 1u);
    rig.mcu().bus().set_tracer(nullptr);
    // The next period's steps 0..179 (the last one also ends the pulse phase:
    // finalize, force sensors).
    auto cycles = step_handler_cycles(rig, origins[0] + kPeriodTcy, 56, 180);
    ASSERT_EQ(cycles.size(), 180u);
    uint64_t worst = *std::max_element(cycles.begin(), cycles.end());
    uint64_t best = *std::min_element(cycles.begin(), cycles.end());
    RecordProperty("step_handler_best_tcy", static_cast<int>(best));
    RecordProperty("step_handler_worst_tcy", static_cast<int>(worst));
    // Regression snapshots of what the cost model charges the compiled
    // handler (the pass's cost table over clang's code for it, vector entry
    // to RETFIE; docs/slave-firmware.md F4, F12), not figures worked out by
    // hand: a plain step 25 Tcy, a step that prepares a fall 45.  The claim
    // they stand for is the next one: with the datasheet's 3-Tcy latency the
    // worst step takes 48 of the 56, leaving 8.
    EXPECT_EQ(best, 25u);
    EXPECT_EQ(worst, 45u);
    EXPECT_LE(worst + kDatasheetLatencyTcy, 56u - 8u);
    rig.run_for_ms(500);
    EXPECT_EQ(rig.mcu().irq().lost(Irq::TMR2), 0u);
}

namespace {

struct StepRun {
    uint64_t lost;
    uint64_t stretch; // the largest excess over K + step x duty, Tcy
};

// Five periods of a variant at -30, 0, +45 degrees (duties 60, 90, 135).
StepRun run_step_variant(int step) {
    SlaveRig rig(rig_config("slave_step" + std::to_string(step)));
    PwmRecorders rec(rig);
    rig.master().actuate(0, 0, kOpenLoop, {-30, 0, 45});
    rig.run_for_ms(100);
    uint64_t from = rig.now();
    uint64_t lost_before = rig.mcu().irq().lost(Irq::TMR2);
    rig.run_for_ms(100);
    const std::array<uint64_t, 3> duties{60, 90, 135};
    const uint64_t k = 9960 - 56 + static_cast<uint64_t>(step); // F4: K grows with the first step
    StepRun r{rig.mcu().irq().lost(Irq::TMR2) - lost_before, 0};
    for (int i = 0; i < 3; ++i) {
        auto p = pulses_from(rec[i], from);
        EXPECT_GE(p.size(), 4u);
        for (const Pulse &q : p) {
            uint64_t ideal = k + static_cast<uint64_t>(step) * duties[static_cast<std::size_t>(i)];
            EXPECT_GE(q.width(), ideal) << "step " << step << " channel " << i;
            r.stretch = std::max(r.stretch, q.width() - std::min(q.width(), ideal));
        }
    }
    return r;
}

} // namespace

// A step shorter than the 48 Tcy of a fall-preparing step delays the next
// step's edge by the difference (stretch, no loss); at or below the 28 Tcy of a plain step the
// backlog never drains and Timer2 interrupts are lost, the count rising and
// the pulses stretching as the step shrinks.
TEST(SlaveFallZone, ShortStepsStretchPulsesThenLoseInterrupts) {
    StepRun s48 = run_step_variant(48);
    EXPECT_EQ(s48.lost, 0u);
    EXPECT_EQ(s48.stretch, 0u);
    StepRun s40 = run_step_variant(40), s32 = run_step_variant(32);
    EXPECT_EQ(s40.lost, 0u);
    EXPECT_EQ(s32.lost, 0u);
    EXPECT_EQ(s40.stretch, 48u - 40u);
    EXPECT_EQ(s32.stretch, 48u - 32u);
    StepRun s28 = run_step_variant(28), s24 = run_step_variant(24), s20 = run_step_variant(20);
    EXPECT_GT(s28.lost, 0u);
    EXPECT_GT(s24.lost, s28.lost);
    EXPECT_GT(s20.lost, s24.lost);
    EXPECT_GT(s28.stretch, s32.stretch);
    EXPECT_GT(s24.stretch, s28.stretch);
    EXPECT_GT(s20.stretch, s24.stretch);
    RecordProperty("lost_per_5_periods_at_28_24_20",
                   std::to_string(s28.lost) + " " + std::to_string(s24.lost) + " " + std::to_string(s20.lost));
}
