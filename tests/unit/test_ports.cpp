#include "io/recorder.h"
#include "test_support.h"

#include <gtest/gtest.h>

using namespace pic18;
using namespace pic18::test;

TEST(Ports, ResetAllInputsReadingExternalLevels) {
    Mcu m(bare_config());
    EXPECT_EQ(m.bus().read(sfr::TRISC), 0xFF);
    EXPECT_EQ(m.bus().read(sfr::TRISA), 0x3F); // RA6 is OSC2 under HS-PLL
    m.pin("RB3").drive_external(0, true);
    EXPECT_EQ(m.bus().read(sfr::PORTB), 0x08);
    EXPECT_EQ(m.bus().read(sfr::LATB), 0x00);
}

TEST(Ports, OutputFollowsLatchAndPortWriteGoesToLatch) {
    Mcu m(bare_config());
    write_at(m, 5, sfr::TRISC, 0xF0);
    write_at(m, 6, sfr::PORTC, 0x05);
    EXPECT_EQ(m.bus().read(sfr::LATC), 0x05);
    EXPECT_EQ(m.bus().read(sfr::PORTC), 0x05);
    EXPECT_TRUE(m.pin("RC0").level());
    EXPECT_FALSE(m.pin("RC1").level());
}

TEST(Ports, BitSetOnPortWritesPinLevelsIntoLatch) {
    // BSF PORTC,0 with RC1 an input held high: RC1's latch picks up the 1.
    Mcu m(bare_config());
    write_at(m, 5, sfr::TRISC, 0xFE);
    m.pin("RC1").drive_external(5, true);
    uint8_t v = m.bus().read(sfr::PORTC);
    m.bus().write(sfr::PORTC, v | 0x01);
    EXPECT_EQ(m.bus().read(sfr::LATC), 0x03);
    // The same through LATC leaves the other latches alone.
    write_at(m, 6, sfr::LATC, 0x00);
    m.bus().write(sfr::LATC, m.bus().read(sfr::LATC) | 0x01);
    EXPECT_EQ(m.bus().read(sfr::LATC), 0x01);
}

TEST(Ports, TrisChangeDrivesLatchedValue) {
    Mcu m(bare_config());
    EdgeRecorder rec(m.pin("RC2"), "RC2");
    write_at(m, 3, sfr::LATC, 0x04);
    EXPECT_TRUE(rec.edges().empty()); // still an input
    write_at(m, 7, sfr::TRISC, 0xFB);
    ASSERT_EQ(rec.edges().size(), 1u);
    EXPECT_EQ(rec.edges()[0].cycle, 7u);
    EXPECT_TRUE(rec.edges()[0].level);
}

TEST(Ports, UnknownPinIsAClearError) {
    Mcu m(bare_config());
    EXPECT_THROW(m.pin("RA6"), std::invalid_argument);
    EXPECT_THROW(m.pin("RD0"), std::invalid_argument);
    EXPECT_THROW(m.pin("rc0"), std::invalid_argument);
}
