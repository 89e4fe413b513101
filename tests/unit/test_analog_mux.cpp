// The 4051-style multiplexer in front of an ADC input: selection from port
// pins, break-before-make switching delays, and the hold capacitor's
// partial charge when a conversion starts right after a switch.
#include "plant/analog_mux.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pic18;
using namespace pic18::test;
namespace b = pic18::bits;

namespace {

constexpr uint8_t kAdcon0 = 0x81; // TAD 64 Tosc (with ADCS2), AN0, ADON
constexpr uint8_t kGo = 0x04;

// A slow part, so that the break-before-make gap spans whole Tcy at 40 MHz.
const AnalogMuxSpec kSlow{100, 150'000, 250'000};

struct Board {
    Mcu m{bare_config()};
    // Selects A, B, C on RB0..RB2, INH on RB3; Z on AN0.
    AnalogMux mux;
    explicit Board(AnalogMuxSpec spec = {})
        : mux(m.core(), m.tcy_ps(), m.pin("RB0"), m.pin("RB1"), m.pin("RB2"), m.an(0), &m.pin("RB3"), spec) {
        m.bus().write(sfr::TRISB, 0xF0);
        m.bus().write(sfr::ADCON1, 0xC0); // right-justified, ADCS2, all analog
    }
    void select(uint64_t cycle, uint8_t code) { write_at(m, cycle, sfr::LATB, code); }
    uint16_t convert_at(uint64_t go) {
        write_at(m, go, sfr::ADCON0, kAdcon0 | kGo);
        m.run_until(go + m.adc().conversion_cycles());
        return static_cast<uint16_t>(m.bus().read(sfr::ADRESH) << 8 | m.bus().read(sfr::ADRESL));
    }
};

} // namespace

TEST(AnalogMux, SwitchingDelaysRoundUpToWholeTcy) {
    Board bd;
    EXPECT_EQ(bd.mux.t_off_cycles(), 1u); // 68 ns
    EXPECT_EQ(bd.mux.t_on_cycles(), 1u);  // 83 ns
    Board slow(kSlow);
    EXPECT_EQ(slow.mux.t_off_cycles(), 2u); // 150 ns
    EXPECT_EQ(slow.mux.t_on_cycles(), 3u);  // 250 ns
}

TEST(AnalogMux, DefaultPartSwitchesInOneTcy) {
    Board bd;
    bd.mux.channel(0).drive(0, 1.0, 1000);
    bd.mux.channel(3).drive(0, 3.0, 1000);
    bd.select(100, 0x03);
    EXPECT_EQ(bd.mux.connected(), 0);
    bd.m.run_until(101);
    EXPECT_EQ(bd.mux.connected(), 3);
    EXPECT_DOUBLE_EQ(bd.m.an(0).voltage(101), 3.0);
}

TEST(AnalogMux, SelectsFromPinsBreakBeforeMake) {
    Board bd(kSlow);
    for (int y = 0; y < 8; ++y)
        bd.mux.channel(y).drive(0, 0.5 * y, 1000);
    EXPECT_EQ(bd.mux.connected(), 0);
    EXPECT_DOUBLE_EQ(bd.m.an(0).voltage(0), 0.0);
    EXPECT_DOUBLE_EQ(bd.m.an(0).resistance(), 1000 + bd.mux.on_ohms());
    bd.select(100, 0x05); // C=1, B=0, A=1: Y5
    bd.m.run_until(101);
    EXPECT_EQ(bd.mux.connected(), 0);
    bd.m.run_until(102);
    EXPECT_EQ(bd.mux.connected(), AnalogMux::kNone);
    EXPECT_TRUE(std::isinf(bd.m.an(0).resistance())) << "Z floats between the switches";
    bd.m.run_until(103);
    EXPECT_EQ(bd.mux.connected(), 5);
    EXPECT_DOUBLE_EQ(bd.m.an(0).voltage(103), 2.5);
    bd.mux.channel(5).drive(200, 1.25, 2000); // the connected channel passes through
    EXPECT_DOUBLE_EQ(bd.m.an(0).voltage(200), 1.25);
    EXPECT_DOUBLE_EQ(bd.m.an(0).resistance(), 2000 + bd.mux.on_ohms());
    bd.select(300, 0x0D); // INH
    bd.m.run_until(400);
    EXPECT_EQ(bd.mux.connected(), AnalogMux::kNone);
}

TEST(AnalogMux, SelectChangedBackBeforeTheSwitchOpensKeepsTheChannel) {
    Board bd(kSlow);
    bd.select(100, 0x01);
    bd.select(101, 0x00);
    bd.m.run_until(200);
    EXPECT_EQ(bd.mux.connected(), 0);
}

// Right after the switch the hold capacitor has charged for only
// (GO - close) Tcy and reads the RC formula; after the settling time it
// reads the input.  tau = CHOLD (RIC + RSS + RS + RON) = 120 pF x (1 + 7 + 1
// + 0.1) kOhm = 1.092 us = 10.92 Tcy; from 0.2 V towards 4.0015 V, code =
// floor(1024/5 (4.0015 - 3.8015 e^(-t/10.92))) for t Tcy of charging (the
// slow part closes 3 Tcy after the select write):
//   t =  0: 0.2 V, 40.96 -> 40
//   t =  1: e^-0.09158 = 0.91249: 0.53266 V, 109.09 -> 109
//   t =  3: e^-0.27473 = 0.75978: 1.11319 V, 227.98 -> 227
//   t =  7: e^-0.64103 = 0.52675: 1.99905 V, 409.41 -> 409
//   t = 17: e^-1.55678 = 0.21081: 3.20009 V, 655.38 -> 655
// A 4 % change of RIC (tau 0.44 %) moves the last two by more than a code.
TEST(AnalogMux, ConversionRightAfterSwitchingReadsThePartialCharge) {
    const double rs = 1000, v0 = 0.2, v1 = 4.0015; // v1: 819.5 LSb, mid-code
    const std::pair<uint64_t, uint16_t> cases[] = {{3, 40}, {4, 109}, {6, 227}, {10, 409}, {20, 655}};
    for (auto [wait, expected] : cases) {
        Board bd(kSlow);
        bd.mux.channel(0).drive(0, v0, rs);
        bd.mux.channel(1).drive(0, v1, rs);
        write_at(bd.m, 10, sfr::ADCON0, kAdcon0); // tracks Y0 until the switch
        bd.select(5000, 0x01);
        EXPECT_EQ(bd.convert_at(5000 + wait), expected) << "GO " << wait << " Tcy after the select write";
    }
    Board bd;
    bd.mux.channel(0).drive(0, v0, rs);
    bd.mux.channel(1).drive(0, v1, rs);
    write_at(bd.m, 10, sfr::ADCON0, kAdcon0);
    bd.select(5000, 0x01);
    // Settled to well under 1/2 LSb after ln(2048 x 3.8 / 5) tau = 7.35 x
    // 1.092 us = 8.03 us, 81 Tcy (the default part closes in 1 Tcy); the half
    // LSb left cannot cross a code edge from mid-code: 819.
    EXPECT_EQ(bd.convert_at(5000 + 1 + 81), 819);
}
