#include "test_support.h"

#include <gtest/gtest.h>

#include <string>

using namespace pic18;
using namespace pic18::test;
namespace b = pic18::bits;

namespace {

// Host functions stand in for firmware ISRs: they note when they ran, spend
// cycles as a firmware ISR would, and reach sync points as instrumented code does.
Mcu *g_mcu = nullptr;
std::string g_log;
bool g_raise_high_in_low = false;
bool g_raise_low_in_high = false;

void spend(uint64_t cycles) { g_mcu->core().set_now(g_mcu->now() + cycles); }
void sync_point() {
    if (g_mcu->now() >= g_mcu->core().horizon())
        g_mcu->core().sync();
}
void note(const char *what) { g_log += std::string(what) + "@" + std::to_string(g_mcu->now()) + " "; }

void high_isr() {
    note("H");
    g_mcu->bus().write(sfr::INTCON,
                       g_mcu->bus().get(sfr::INTCON) & ~(1u << b::INTCON::TMR0IF)); // as the firmware clears it
    spend(5);
    if (g_raise_low_in_high)
        g_mcu->irq().raise(Irq::TMR1);
    spend(5);
    sync_point();
}

void low_isr() {
    note("L");
    g_mcu->bus().write(sfr::PIR1, g_mcu->bus().get(sfr::PIR1) & ~(1u << b::PIR1::TMR1IF)); // as the firmware clears it
    spend(2);
    if (g_raise_high_in_low)
        g_mcu->irq().raise(Irq::TMR0);
    spend(3);
    sync_point();
    spend(5);
    note("L-end");
}

struct Fixture : ::testing::Test {
    Mcu m{bare_config()};
    void SetUp() override {
        g_mcu = &m;
        g_log.clear();
        g_raise_high_in_low = g_raise_low_in_high = false;
        m.irq().set_isr(Vector::High, &high_isr);
        m.irq().set_isr(Vector::Low, &low_isr);
    }
};

} // namespace

TEST_F(Fixture, CompatibilityModeNeedsGie) {
    m.irq().raise(Irq::TMR0);
    write_at(m, 10, sfr::INTCON, 0x24); // TMR0IE, TMR0IF, GIE off
    m.run_until(100);
    EXPECT_EQ(g_log, "");
    write_at(m, 100, sfr::INTCON, 0xA4); // GIE
    m.run_until(200);
    EXPECT_EQ(g_log, "H@103 ");
    EXPECT_EQ(m.irq().stats(Vector::High).count, 1u);
    // The request dates from cycle 10 (flag and enable set); GIE off counts.
    EXPECT_EQ(m.irq().stats(Vector::High).worst_latency, 93u);
    EXPECT_TRUE(m.bus().bit(sfr::INTCON, b::INTCON::GIE)); // RETFIE set it again
}

// The peaks since the last take are the telemetry's per-interval worst
// cases; the run's maxima stay.  The ISR spends 5 + 5 Tcy; the first
// request waits from 10 to GIE at 100 and then the 3-Tcy latency: 93.
TEST_F(Fixture, TakePeaksStartsANewInterval) {
    m.irq().raise(Irq::TMR0);
    write_at(m, 10, sfr::INTCON, 0x24);
    write_at(m, 100, sfr::INTCON, 0xA4);
    m.run_until(150);
    IsrPeaks first = m.irq().take_peaks(Vector::High);
    EXPECT_EQ(first.max_cycles, 10u);
    EXPECT_EQ(first.worst_latency, 93u);
    EXPECT_EQ(m.irq().take_peaks(Vector::High).worst_latency, 0u); // nothing since
    m.run_until(200);
    m.irq().raise(Irq::TMR0);
    m.run_until(300);
    IsrPeaks second = m.irq().take_peaks(Vector::High);
    EXPECT_EQ(second.max_cycles, 10u);
    EXPECT_EQ(second.worst_latency, 3u);
    EXPECT_EQ(m.irq().stats(Vector::High).worst_latency, 93u);
}

TEST_F(Fixture, PeripheralSourcesNeedPeie) {
    write_at(m, 10, sfr::PIE1, 1u << b::PIE1::TMR1IE);
    write_at(m, 10, sfr::INTCON, 0x80);
    m.irq().raise(Irq::TMR1);
    m.run_until(50);
    EXPECT_EQ(m.irq().stats(Vector::High).count, 0u);
    write_at(m, 50, sfr::INTCON, 0xC0);
    m.run_until(60);
    EXPECT_EQ(m.irq().stats(Vector::High).count, 1u); // compatibility mode: one vector
}

struct Priority : Fixture {
    void SetUp() override {
        Fixture::SetUp();
        write_at(m, 1, sfr::RCON, 1u << b::RCON::IPEN);
        write_at(m, 1, sfr::IPR1, 0); // TMR1 low priority, TMR0 high (INTCON2 reset)
        write_at(m, 1, sfr::PIE1, 1u << b::PIE1::TMR1IE);
        write_at(m, 1, sfr::INTCON, 0xE0); // GIEH, GIEL, TMR0IE
    }
};

TEST_F(Priority, HighPreemptsLow) {
    g_raise_high_in_low = true;
    m.run_until(100);
    m.irq().raise(Irq::TMR1);
    m.run_until(200);
    // TMR0 is raised at 105 inside the low ISR; the high ISR starts 3 Tcy later
    // and the low one resumes after it, charged for the time it was preempted.
    EXPECT_EQ(g_log, "L@103 H@108 L-end@126 ");
    EXPECT_EQ(m.irq().stats(Vector::Low).max_cycles, 23u);
}

TEST_F(Priority, LowWaitsForHigh) {
    g_raise_low_in_high = true;
    m.run_until(200);
    m.irq().raise(Irq::TMR0);
    m.run_until(300);
    // TMR1 is raised at 208 inside the high ISR; the low ISR starts only after
    // RETFIE (213) + 3.
    EXPECT_EQ(g_log, "H@203 L@216 L-end@226 ");
    EXPECT_EQ(m.irq().stats(Vector::Low).worst_latency, 8u);
}

// The high ISR clears TMR0IF and the pending low TMR1IF; 2 Tcy later TMR2
// (also low) raises its flag.  The low ISR clears TMR2IF.
void clear_then_raise_high_isr() {
    note("H");
    g_mcu->bus().write(sfr::INTCON, g_mcu->bus().get(sfr::INTCON) & ~(1u << b::INTCON::TMR0IF));
    g_mcu->bus().write(sfr::PIR1, g_mcu->bus().get(sfr::PIR1) & ~(1u << b::PIR1::TMR1IF));
    spend(2);
    g_mcu->irq().raise(Irq::TMR2);
    spend(8);
    sync_point();
}

void clear_tmr2_low_isr() {
    note("L");
    g_mcu->bus().write(sfr::PIR1, g_mcu->bus().get(sfr::PIR1) & ~(1u << b::PIR1::TMR2IF));
    spend(4);
}

// TMR0 (high) and TMR1 (low) raised at 100: the high ISR at 103 clears both
// flags, TMR2 raises at 105, RETFIE at 113, the low ISR at 116.  The low
// vector's request dates from 105, TMR2's own: TMR1's, from 100, ended when
// its flag was cleared.  A latency of 11, not 16.
TEST_F(Priority, ARequestAfterAClearedOneDatesFromItsOwnFlag) {
    m.irq().set_isr(Vector::High, &clear_then_raise_high_isr);
    m.irq().set_isr(Vector::Low, &clear_tmr2_low_isr);
    write_at(m, 1, sfr::PIE1, 1u << b::PIE1::TMR1IE | 1u << b::PIE1::TMR2IE);
    m.run_until(100);
    m.irq().raise(Irq::TMR0);
    m.irq().raise(Irq::TMR1);
    m.run_until(200);
    EXPECT_EQ(g_log, "H@103 L@116 ");
    EXPECT_EQ(m.irq().stats(Vector::Low).count, 1u);
    EXPECT_EQ(m.irq().stats(Vector::Low).worst_latency, 11u);
}

// INT0 has no priority bit: with IPEN it is always a high-priority source,
// so it vectors with GIEL clear (the low vector masked).
void int0_isr() {
    note("H");
    g_mcu->bus().write(sfr::INTCON,
                       g_mcu->bus().get(sfr::INTCON) & ~(1u << b::INTCON::INT0IF)); // as the firmware clears it
    spend(4);
}

TEST_F(Priority, Int0IsAlwaysHighPriority) {
    m.irq().set_isr(Vector::High, &int0_isr);
    write_at(m, 10, sfr::INTCON, 1u << b::INTCON::GIEH | 1u << b::INTCON::INT0IE); // GIEL clear
    m.run_until(50);
    m.irq().raise(Irq::INT0);
    m.run_until(100);
    EXPECT_EQ(g_log, "H@53 ");
    EXPECT_EQ(m.irq().stats(Vector::High).count, 1u);
    EXPECT_EQ(m.irq().stats(Vector::Low).count, 0u);
}

TEST_F(Fixture, FlagSetAgainWhilePendingIsLost) {
    m.bus().write(sfr::INTCON, 0x20); // TMR0IE, GIE off: pending, not taken
    m.irq().raise(Irq::TMR0);
    m.irq().raise(Irq::TMR0);
    EXPECT_EQ(m.irq().lost(Irq::TMR0), 1u);
    EXPECT_EQ(m.irq().raised(Irq::TMR0), 2u);
}

TEST_F(Fixture, DisabledSourcesFlagIsNotLost) {
    m.irq().raise(Irq::TMR0);
    m.irq().raise(Irq::TMR0);
    EXPECT_EQ(m.irq().lost(Irq::TMR0), 0u) << "TMR0IE is clear: the flag is only a status";
    EXPECT_EQ(m.irq().raised(Irq::TMR0), 2u);
}

TEST_F(Fixture, InterruptWithoutIsrIsAFault) {
    m.irq().set_isr(Vector::High, nullptr);
    write_at(m, 1, sfr::INTCON, 0xA0);
    m.irq().raise(Irq::TMR0);
    EXPECT_THROW(m.run_until(10), SimError);
}

// The datasheet's reset values (register 8-2, INTCON2: 1111 -1-1): the
// unimplemented bits 3 and 1 read 0 and cannot be set.
TEST(InterruptRegisters, Intcon2ResetsTo0xF5AndKeepsItsUnimplementedBitsClear) {
    Mcu m(McuConfig{});
    EXPECT_EQ(m.bus().read(sfr::INTCON2), 0xF5);
    m.bus().write(sfr::INTCON2, 0xFF);
    EXPECT_EQ(m.bus().read(sfr::INTCON2), 0xF5);
}
