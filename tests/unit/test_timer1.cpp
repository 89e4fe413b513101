#include "test_support.h"

#include <gtest/gtest.h>

using namespace pic18;
using namespace pic18::test;
namespace b = pic18::bits;

namespace {

constexpr uint8_t kOn = 0x01; // TMR1ON, internal clock, 1:1
constexpr uint8_t kRd16 = 0x80;
constexpr uint8_t kExternal = 0x02; // TMR1CS
constexpr uint8_t kOsc = 0x08;      // T1OSCEN

uint64_t first_flag_cycle(Mcu &m, uint64_t from, uint64_t to) {
    for (uint64_t c = from; c <= to; ++c) {
        m.run_until(c);
        if (m.bus().bit(sfr::PIR1, b::PIR1::TMR1IF))
            return c;
    }
    return kNever;
}

void pulse(Mcu &m, Pin &pin, uint64_t at) {
    m.run_until(at);
    pin.drive_external(m.now(), true);
    m.run_until(at + 5);
    pin.drive_external(m.now(), false);
}

} // namespace

TEST(Timer1, ResetStateIsOff) {
    Mcu m(bare_config());
    EXPECT_EQ(m.bus().read(sfr::T1CON), 0x00);
    m.run_until(5000);
    EXPECT_EQ(m.timer1().count(), 0);
    m.bus().write(sfr::T1CON, 0xFF);
    EXPECT_EQ(m.bus().read(sfr::T1CON), 0xBF) << "bit 6 is unimplemented";
}

TEST(Timer1, OverflowEvery65536TimesPrescale) {
    for (uint8_t ps = 0; ps < 4; ++ps) {
        Mcu m(bare_config());
        write_at(m, 10, sfr::T1CON, static_cast<uint8_t>(kOn | ps << 4));
        write_at(m, 20, sfr::TMR1H, 0xFF); // RD16=0: straight into the counter
        write_at(m, 20, sfr::TMR1L, 0x00); // clears the prescaler
        uint64_t p = 1u << ps;
        uint64_t expected = 20 + 256 * p;
        EXPECT_EQ(first_flag_cycle(m, expected - 3, expected + 3), expected) << "prescale " << p;
        m.bus().write(sfr::PIR1, 0);
        uint64_t next = expected + 65536 * p;
        EXPECT_EQ(first_flag_cycle(m, next - 3, next + 3), next) << "prescale " << p;
    }
}

TEST(Timer1, CountsOneIncrementPerPrescaledTcy) {
    Mcu m(bare_config());
    write_at(m, 10, sfr::T1CON, kOn | 0x30); // 1:8
    write_at(m, 20, sfr::TMR1L, 0);
    EXPECT_EQ(read_at(m, 27, sfr::TMR1L), 0);
    EXPECT_EQ(read_at(m, 28, sfr::TMR1L), 1);
    EXPECT_EQ(read_at(m, 20 + 8 * 300, sfr::TMR1L), 300 & 0xFF);
}

// RD16: the TMR1L read latches the high byte, so a read straddling the
// low-byte rollover (0x12FF -> 0x1300) stays coherent.
TEST(Timer1, Rd16ReadIsCoherentAcrossLowByteRollover) {
    Mcu m(bare_config());
    write_at(m, 10, sfr::T1CON, kRd16 | kOn);
    write_at(m, 20, sfr::TMR1H, 0x12);
    EXPECT_EQ(m.timer1().count() >> 8, 0) << "TMR1H alone is only the buffer";
    write_at(m, 21, sfr::TMR1L, 0xF0); // loads 0x12F0
    EXPECT_EQ(m.timer1().count(), 0x12F0);
    EXPECT_EQ(read_at(m, 21 + 0x0F, sfr::TMR1L), 0xFF);
    m.run_until(21 + 0x0F + 40); // the counter is at 0x1327
    EXPECT_EQ(m.bus().read(sfr::TMR1H), 0x12);
    EXPECT_EQ(m.bus().read(sfr::TMR1L), 0x27);
    EXPECT_EQ(m.bus().read(sfr::TMR1H), 0x13);
}

TEST(Timer1, EightBitModeReadsTheMovingHighByte) {
    Mcu m(bare_config());
    write_at(m, 10, sfr::T1CON, kOn);
    write_at(m, 20, sfr::TMR1H, 0x12);
    write_at(m, 20, sfr::TMR1L, 0xF0);
    EXPECT_EQ(read_at(m, 20 + 0x0F, sfr::TMR1L), 0xFF);
    EXPECT_EQ(read_at(m, 20 + 0x0F + 1, sfr::TMR1H), 0x13) << "no buffer: the torn read 0x13FF";
}

TEST(Timer1, LowByteWriteClearsPrescalerHighByteBufferDoesNot) {
    Mcu m(bare_config());
    write_at(m, 10, sfr::T1CON, kRd16 | kOn | 0x30); // 1:8
    write_at(m, 20, sfr::TMR1L, 0);
    write_at(m, 20 + 7, sfr::TMR1H, 0); // buffer only: the prescaler keeps its 7
    EXPECT_EQ(read_at(m, 20 + 8, sfr::TMR1L), 1);
    write_at(m, 20 + 8 + 7, sfr::TMR1L, 0); // 7 counts lost
    EXPECT_EQ(read_at(m, 20 + 8 + 7 + 7, sfr::TMR1L), 0);
    EXPECT_EQ(read_at(m, 20 + 8 + 7 + 8, sfr::TMR1L), 1);
}

TEST(Timer1, ExternalClockFromT1ckiOrTheOscillatorPin) {
    Mcu m(bare_config());
    write_at(m, 10, sfr::T1CON, kOn | kExternal);
    Pin &t1cki = m.pin("RC0"), &t1osi = m.pin("RC1");
    for (int i = 0; i < 3; ++i) {
        pulse(m, t1cki, 100 + 20 * i);
        pulse(m, t1osi, 110 + 20 * i);
    }
    EXPECT_EQ(m.timer1().count(), 3) << "T1OSCEN=0: only RC0/T1CKI counts";
    m.bus().write(sfr::T1CON, kOn | kExternal | kOsc);
    for (int i = 0; i < 2; ++i) {
        pulse(m, t1cki, 200 + 20 * i);
        pulse(m, t1osi, 210 + 20 * i);
    }
    EXPECT_EQ(m.timer1().count(), 5) << "T1OSCEN=1: only RC1/T1OSI counts";
    m.run_until(10000);
    EXPECT_EQ(m.timer1().count(), 5) << "no internal counting in external mode";
}

TEST(Timer1, ExternalOverflowSetsFlag) {
    Mcu m(bare_config());
    write_at(m, 10, sfr::T1CON, kOn | kExternal | 0x04); // asynchronous
    write_at(m, 11, sfr::TMR1H, 0xFF);
    write_at(m, 11, sfr::TMR1L, 0xFF);
    m.pin("RC0").drive_external(20, true);
    EXPECT_TRUE(m.bus().bit(sfr::PIR1, b::PIR1::TMR1IF));
    EXPECT_EQ(m.timer1().count(), 0);
}

TEST(Timer1, StoppedTimerHolds) {
    Mcu m(bare_config());
    write_at(m, 10, sfr::T1CON, kOn);
    write_at(m, 20, sfr::TMR1L, 0);
    write_at(m, 50, sfr::T1CON, 0x00);
    EXPECT_EQ(read_at(m, 1'000'000, sfr::TMR1L), 30);
    EXPECT_FALSE(m.bus().bit(sfr::PIR1, b::PIR1::TMR1IF));
}

// Spin loops reading the counter must not be fast-forwarded (decision R11).
TEST(Timer1, CounterRegistersAreNotStable) {
    Mcu m(bare_config());
    EXPECT_FALSE(m.bus().stable(sfr::TMR1L));
    EXPECT_FALSE(m.bus().stable(sfr::TMR1H));
    EXPECT_TRUE(m.bus().stable(sfr::T1CON));
}
