// The simulator's view of the generated register map (pic18/sfr_map.h).
#include <pic18/sfr_map.h>

#include "pic18_abi.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string_view>

namespace {

using namespace pic18;

bool unimplemented(unsigned addr) {
    return std::any_of(std::begin(kUnimplemented), std::end(kUnimplemented),
                       [&](const AddrRange &r) { return r.first <= addr && addr <= r.last; });
}

bool implemented(unsigned addr) {
    return std::any_of(std::begin(kSfrTable), std::end(kSfrTable), [&](const SfrInfo &s) { return s.addr == addr; });
}

TEST(SfrMap, Addresses) {
    EXPECT_EQ(sfr::TMR0L, 0xFD6);
    EXPECT_EQ(sfr::TMR0, sfr::TMR0L);
    EXPECT_EQ(sfr::TMR1, 0xFCE);
    EXPECT_EQ(sfr::FSR0, 0xFE9);
    EXPECT_EQ(sfr::INTCON, 0xFF2);
    EXPECT_EQ(sfr::INTCON1, sfr::INTCON);
    EXPECT_EQ(sfr::DDRA, sfr::TRISA);
    EXPECT_EQ(sfr::RXB0CON, 0xF60);
}

TEST(SfrMap, Bits) {
    EXPECT_EQ(bits::INTCON::TMR0IF, 2);
    EXPECT_EQ(bits::INTCON::GIE, 7);
    EXPECT_EQ(bits::INTCON1::GIE, 7);
    EXPECT_EQ(bits::T0CON::TMR0ON, 7);
    EXPECT_EQ(bits::T0CON::T0PS, 0);
    EXPECT_EQ(bits::T0CON::T0PS_width, 3);
    EXPECT_EQ(bits::T2CON::TOUTPS, 3);
    EXPECT_EQ(bits::T2CON::TOUTPS_width, 4);
    EXPECT_EQ(bits::ADCON0::CHS, 3);
    EXPECT_EQ(bits::ADCON0::GO_DONE, 2);
    EXPECT_EQ(bits::INTCON2::nRBPU, 7);
    EXPECT_EQ(bits::PORTB::RB0, 0);
}

TEST(SfrMap, MatchesFirmwareAbi) {
    EXPECT_EQ(kDataSize, PIC18_DATA_SIZE);
    EXPECT_EQ(kSfrFirst, PIC18_SFR_FIRST);
}

TEST(SfrMap, TableIsSortedWithOneNamePerAddress) {
    EXPECT_TRUE(std::adjacent_find(std::begin(kSfrTable), std::end(kSfrTable), [](const SfrInfo &a, const SfrInfo &b) {
                    return a.addr >= b.addr;
                }) == std::end(kSfrTable));
    auto tmr0 =
        std::find_if(std::begin(kSfrTable), std::end(kSfrTable), [](const SfrInfo &s) { return s.addr == sfr::TMR0L; });
    ASSERT_NE(tmr0, std::end(kSfrTable));
    EXPECT_EQ(std::string_view(tmr0->name), "TMR0L");
}

TEST(SfrMap, UnimplementedRanges) {
    EXPECT_TRUE(unimplemented(0xF2F));
    EXPECT_TRUE(unimplemented(0xFD4));
    EXPECT_FALSE(unimplemented(sfr::TMR0L));
    for (const AddrRange &r : kUnimplemented) {
        EXPECT_LE(r.first, r.last);
        EXPECT_GE(r.first, kSfrFirst);
        EXPECT_LT(r.last, kDataSize);
    }
}

TEST(SfrMap, EverySfrAddressIsImplementedOrNot) {
    for (unsigned a = kSfrFirst; a < kDataSize; ++a)
        EXPECT_NE(implemented(a), unimplemented(a)) << std::hex << a;
}

TEST(SfrMap, ConfigRegisters) {
    ASSERT_GT(std::size(kConfigRegs), 0u);
    EXPECT_EQ(std::string_view(kConfigRegs[0].name), "CONFIG1H");
    EXPECT_EQ(kConfigRegs[0].addr, 0x300001u);
}

} // namespace
