// The slave's software PWM (docs/slave-firmware.md, F2-F4): period and
// pulse widths in Tcy from RC0..RC2's recorded edges, angles commanded over
// CAN by the master stand-in.
#include "slave_support.h"

#include <gtest/gtest.h>

using namespace pic18;
using namespace pic18::test;

namespace {

// Pulse width = K + PWM_STEP_TCY x (position + 90) Tcy (F4).
constexpr uint64_t kK = 9960;
constexpr uint64_t kStep = 56;

constexpr uint64_t expected_width(int deg) { return kK + kStep * static_cast<uint64_t>(deg + 90); }
static_assert(expected_width(0) == 15000, "0 degrees is a 1.500 ms pulse");

} // namespace

TEST(SlavePwm, PeriodAndWidthAreExactOnAllChannels) {
    SlaveRig rig(rig_config("slave_nominal"));
    rig.master().actuate(0, 0, kOpenLoop, {-90, 0, 90});
    rig.run_for_ms(kCalibratedMs);
    PwmRecorders rec(rig);
    const std::array<std::array<int, 3>, 4> commands{{{-90, 0, 90}, {-45, 30, 7}, {-1, 1, 89}, {60, -60, -89}}};
    for (const auto &deg : commands) {
        rig.master().actuate(rig.now(), 0, kOpenLoop, deg);
        rig.run_for_ms(60); // the packet, the trajectory's free step, one pulse latched
        uint64_t from = rig.now();
        rig.run_for_ms(200);
        for (int i = 0; i < 3; ++i) {
            auto p = pulses_from(rec[i], from);
            ASSERT_GE(p.size(), 9u) << "channel " << i;
            for (const Pulse &q : p)
                EXPECT_EQ(q.width(), expected_width(deg[static_cast<std::size_t>(i)]))
                    << "channel " << i << " at " << deg[static_cast<std::size_t>(i)] << " degrees, rise " << q.rise;
        }
    }
    for (int i = 0; i < 3; ++i) {
        auto all = pulses(rec[i]);
        ASSERT_GE(all.size(), 50u);
        for (std::size_t k = 1; k < all.size(); ++k)
            EXPECT_EQ(all[k].rise - all[k - 1].rise, kPeriodTcy) << "channel " << i << " pulse " << k;
        EXPECT_EQ(all.front().rise, pulses(rec[0]).front().rise) << "one LATC write raises all three";
    }
    EXPECT_EQ(rig.mcu().irq().lost(Irq::TMR2), 0u);
    EXPECT_EQ(rig.mcu().irq().lost(Irq::TMR1), 0u);
}

// Actuation packets every 1.3 ms: the low-priority CAN interrupt runs
// inside fall zones and at rises too, and the high-priority PWM preempts it
// without moving an edge.
TEST(SlavePwm, CanTrafficDoesNotMoveTheEdges) {
    SlaveRig rig(rig_config("slave_nominal"));
    rig.master().actuate(0, 0, kOpenLoop, {-20, 45, 80});
    rig.run_for_ms(kCalibratedMs);
    rig.master().actuate(rig.now(), 0, kOpenLoop, {-20, 45, 80});
    rig.run_for_ms(60);
    PwmRecorders rec(rig);
    uint64_t low_before = rig.mcu().irq().stats(Vector::Low).count;
    for (int k = 0; k < 150; ++k) {
        rig.master().actuate(rig.now(), 0, kOpenLoop, {-20, 45, 80});
        rig.run_for_ms(1.3);
    }
    EXPECT_GE(rig.mcu().irq().stats(Vector::Low).count - low_before, 150u);
    const std::array<int, 3> deg{-20, 45, 80};
    for (int i = 0; i < 3; ++i) {
        auto p = pulses(rec[i]);
        ASSERT_GE(p.size(), 9u);
        for (std::size_t k = 0; k < p.size(); ++k) {
            EXPECT_EQ(p[k].width(), expected_width(deg[static_cast<std::size_t>(i)])) << "channel " << i;
            if (k) {
                EXPECT_EQ(p[k].rise - p[k - 1].rise, kPeriodTcy) << "channel " << i;
            }
        }
    }
    EXPECT_EQ(rig.master().sensor0().size(), 152u);
}

// Determinism: the spin loops of waitTick and wait skipped or stepped
// through give the same edges to the cycle, PWM and busy pin alike.
TEST(SlavePwm, SpinFastForwardChangesNoEdge) {
    auto record = [](bool spin_ff) {
        SlaveRigConfig c = rig_config("slave_nominal");
        c.spin_fast_forward = spin_ff;
        SlaveRig rig(c);
        PwmRecorders rec(rig);
        EdgeRecorder busy(rig.mcu().pin("RB" + std::to_string(PIN_BUSY_BIT)), "busy");
        rig.master().actuate(0, 0, kOpenLoop, {-20, 45, 80});
        rig.run_for_ms(kCalibratedMs + 100);
        std::vector<uint64_t> edges;
        const std::array<const EdgeRecorder *, 4> all{&rec[0], &rec[1], &rec[2], &busy};
        for (const EdgeRecorder *r : all)
            for (const Edge &e : r->edges())
                edges.push_back(e.cycle * 2 + (e.level ? 1 : 0));
        return edges;
    };
    std::vector<uint64_t> skipped = record(true), stepped = record(false);
    EXPECT_GT(skipped.size(), 800u);
    EXPECT_EQ(skipped, stepped);
}

// F13: the slave drives the PWM from power-up at the home positions (0
// degrees), where the manual waits for the master's first actuation order;
// calibration then gives each servo that order's position.  Without an order
// for 300 ms: every channel pulses 15 000 Tcy (1.500 ms) from the first
// rise, the first Timer1 overflow 50 000 Tcy (5 ms) after initPic, so
// rises at 5 + 20 k ms, k = 0..14 ending before 300: 15 pulses; the first
// pulses after the order have its widths.
TEST(SlavePwm, HomePulsesFromPowerUpThenTheFirstOrdersPositions) {
    SlaveRig rig(rig_config("slave_nominal"));
    PwmRecorders rec(rig);
    rig.run_for_ms(300);
    for (int i = 0; i < 3; ++i) {
        auto p = pulses(rec[i]);
        ASSERT_EQ(p.size(), 15u) << "channel " << i << ": 300 ms of 20-ms periods";
        for (const Pulse &q : p)
            EXPECT_EQ(q.width(), expected_width(0)) << "channel " << i;
    }
    const std::array<int, 3> deg{-45, 30, 60};
    uint64_t order = rig.now();
    rig.master().actuate(order, 0, kOpenLoop, deg);
    rig.run_for_ms(100);
    for (int i = 0; i < 3; ++i) {
        auto p = pulses_from(rec[i], order);
        ASSERT_GE(p.size(), 4u) << "channel " << i;
        EXPECT_EQ(p.front().width(), expected_width(deg[static_cast<std::size_t>(i)])) << "channel " << i;
    }
}
