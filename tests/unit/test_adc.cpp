#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pic18;
using namespace pic18::test;
namespace b = pic18::bits;

namespace {

constexpr uint8_t kAdon = 0x01;
constexpr uint8_t kGo = 0x04;
constexpr uint8_t kRightJustified = 0x80; // ADFM
constexpr uint8_t kFosc64 = 0x80;         // ADCS1:0 = 10 with ADCS2 = 1
constexpr uint8_t kAdcs2 = 0x40;

McuConfig at_fosc(double hz) { return McuConfig{"mcu0", hz, true}; }

uint64_t flag_cycle(Mcu &m, uint64_t from, uint64_t to) {
    for (uint64_t c = from; c <= to; ++c) {
        m.run_until(c);
        if (m.bus().bit(sfr::PIR1, b::PIR1::ADIF))
            return c;
    }
    return kNever;
}

uint16_t result(Mcu &m) { return static_cast<uint16_t>(m.bus().read(sfr::ADRESH) << 8 | m.bus().read(sfr::ADRESL)); }

// Convert AN<channel> at `go` with TAD = 64 Tosc, right-justified; the result.
uint16_t convert_at(Mcu &m, uint64_t go, uint8_t channel = 0) {
    uint8_t adcon0 = static_cast<uint8_t>(kFosc64 | channel << 3 | kAdon);
    write_at(m, go, sfr::ADCON0, adcon0 | kGo);
    m.run_until(go + m.adc().conversion_cycles());
    EXPECT_FALSE(m.bus().bit(sfr::ADCON0, b::ADCON0::GO));
    return result(m);
}

uint16_t code(double v) { return static_cast<uint16_t>(std::floor(v / 5.0 * 1024)); }

} // namespace

// The GO write's Q4 to the Q4 that loads the result is 12 TAD, and the
// instruction after that Q4 is the first to see ADIF (decisions A1): with TAD
// = k Tosc = k/4 Tcy, 12 k/4 + 1 = 3k + 1 Tcy after the write's cycle.  The
// RC oscillator (TAD 4 us typical) starts 1 Tcy after GO and the load waits
// for the next Q4: ceil(1 + 48 us / Tcy) + 1 Tcy (482 at 40 MHz, 242 at 20,
// 50 at 4).  TADs under 1.6 us still convert and are counted.
TEST(Adc, GoToAdifIsTwelveTadPlusOneTcyForEveryAdcsSetting) {
    struct Setting {
        uint8_t adcs;  // ADCS2:ADCS1:ADCS0
        unsigned tosc; // 0: RC
    };
    const Setting settings[] = {{0, 2}, {4, 4}, {1, 8}, {5, 16}, {2, 32}, {6, 64}, {3, 0}, {7, 0}};
    for (double fosc : {40e6, 20e6, 4e6}) {
        double tcy_s = 4 / fosc;
        for (Setting s : settings) {
            Mcu m(at_fosc(fosc));
            m.bus().write(sfr::ADCON1, static_cast<uint8_t>((s.adcs & 4 ? kAdcs2 : 0) | kRightJustified));
            uint8_t adcon0 = static_cast<uint8_t>((s.adcs & 3) << 6 | kAdon);
            write_at(m, 10, sfr::ADCON0, adcon0);
            write_at(m, 100, sfr::ADCON0, adcon0 | kGo);
            uint64_t expected =
                s.tosc ? 3 * s.tosc + 1 : static_cast<uint64_t>(std::ceil(1 + 48e-6 / tcy_s - 1e-9)) + 1;
            EXPECT_EQ(m.adc().conversion_cycles(), expected);
            EXPECT_EQ(flag_cycle(m, 100, 100 + expected + 2), 100 + expected)
                << fosc / 1e6 << " MHz, ADCS " << int(s.adcs);
            EXPECT_FALSE(m.bus().bit(sfr::ADCON0, b::ADCON0::GO));
            double tad_s = s.tosc ? s.tosc * tcy_s / 4 : 4e-6;
            EXPECT_EQ(m.adc().tad_too_short(), tad_s < 1.6e-6 - 1e-12 ? 1u : 0u)
                << fosc / 1e6 << " MHz, ADCS " << int(s.adcs);
        }
    }
}

// TAD = 64 Tosc = 16 Tcy: the write at 100 is first seen at 100 + 12 x 16 + 1.
TEST(Adc, GoClearsAndAdifSetsInTheSameCycle) {
    Mcu m(bare_config());
    write_at(m, 10, sfr::ADCON0, kFosc64 | kAdon);
    m.bus().write(sfr::ADCON1, kAdcs2);
    write_at(m, 100, sfr::ADCON0, kFosc64 | kAdon | kGo);
    EXPECT_TRUE(m.bus().bit(sfr::ADCON0, b::ADCON0::GO) && !m.bus().bit(sfr::PIR1, b::PIR1::ADIF));
    m.run_until(100 + 192);
    EXPECT_TRUE(m.bus().bit(sfr::ADCON0, b::ADCON0::GO) && !m.bus().bit(sfr::PIR1, b::PIR1::ADIF));
    m.run_until(100 + 193);
    EXPECT_TRUE(!m.bus().bit(sfr::ADCON0, b::ADCON0::GO) && m.bus().bit(sfr::PIR1, b::PIR1::ADIF));
}

TEST(Adc, SettledInputReadsItsCodeInBothJustifications) {
    Mcu m(bare_config());
    m.an(0).drive(0, 3.0, 1000); // 3.0 V: 614.4 LSb
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified);
    write_at(m, 10, sfr::ADCON0, kFosc64 | kAdon);
    EXPECT_EQ(convert_at(m, 2000), 614);
    EXPECT_EQ(m.bus().read(sfr::ADRESH), 0x02);
    EXPECT_EQ(m.bus().read(sfr::ADRESL), 0x66);
    m.bus().write(sfr::ADCON1, kAdcs2); // left-justified
    convert_at(m, 3000);
    EXPECT_EQ(m.bus().read(sfr::ADRESH), 614 >> 2);
    EXPECT_EQ(m.bus().read(sfr::ADRESL), (614 & 3) << 6);
}

TEST(Adc, ClearingGoAbortsAndKeepsThePreviousResult) {
    Mcu m(bare_config());
    m.an(0).drive(0, 3.0, 1000);
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified);
    write_at(m, 10, sfr::ADCON0, kFosc64 | kAdon);
    EXPECT_EQ(convert_at(m, 2000), 614);
    m.bus().write(sfr::PIR1, 0);
    m.an(0).drive(m.now(), 1.0, 1000);
    write_at(m, 5000, sfr::ADCON0, kFosc64 | kAdon | kGo);
    write_at(m, 5100, sfr::ADCON0, kFosc64 | kAdon); // abort halfway
    m.run_until(6000);
    EXPECT_FALSE(m.bus().bit(sfr::PIR1, b::PIR1::ADIF));
    EXPECT_FALSE(m.adc().converting());
    EXPECT_EQ(result(m), 614);
    EXPECT_EQ(convert_at(m, 7000), code(1.0));
}

TEST(Adc, PreviousResultStaysUntilTheNewOneLands) {
    Mcu m(bare_config());
    m.an(0).drive(0, 3.0, 1000);
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified);
    write_at(m, 10, sfr::ADCON0, kFosc64 | kAdon);
    EXPECT_EQ(convert_at(m, 2000), 614);
    m.an(0).drive(m.now(), 1.0, 1000);
    write_at(m, 5000, sfr::ADCON0, kFosc64 | kAdon | kGo); // seen 12 x 16 + 1 Tcy later
    m.run_until(5000 + 192);
    EXPECT_EQ(result(m), 614);
    m.run_until(5000 + 193);
    EXPECT_EQ(result(m), code(1.0));
}

TEST(Adc, GoWithTheConverterOffDoesNothing) {
    Mcu m(bare_config());
    write_at(m, 10, sfr::ADCON0, kFosc64 | kGo);
    EXPECT_FALSE(m.bus().bit(sfr::ADCON0, b::ADCON0::GO));
    m.run_until(1000);
    EXPECT_FALSE(m.bus().bit(sfr::PIR1, b::PIR1::ADIF));
    EXPECT_EQ(m.adc().conversions(), 0u);
}

// PCFG: analog pins read 0 in PORTA; AN4 is RA5.
TEST(Adc, PcfgChoosesAnalogPinsWhichReadZero) {
    Mcu m(bare_config());
    for (const char *pin : {"RA0", "RA1", "RA2", "RA3", "RA4", "RA5"})
        m.pin(pin).drive_external(0, true);
    EXPECT_EQ(m.bus().read(sfr::PORTA), 0x10) << "power-on PCFG=0000: AN0-AN4 analog";
    m.bus().write(sfr::ADCON1, 0x06);
    EXPECT_EQ(m.bus().read(sfr::PORTA), 0x3F) << "PCFG=011x: all digital";
    m.bus().write(sfr::ADCON1, 0x0E);
    EXPECT_EQ(m.bus().read(sfr::PORTA), 0x3E) << "PCFG=1110: AN0 only";
    m.bus().write(sfr::ADCON1, 0x04);
    EXPECT_EQ(m.bus().read(sfr::PORTA), 0x34) << "PCFG=0100: AN0, AN1, AN3";
    m.bus().write(sfr::ADCON1, 0x0D);
    EXPECT_EQ(m.bus().read(sfr::PORTA), 0x30) << "PCFG=1101: AN0-AN3";
}

TEST(Adc, ReferencesFromAn3AndAn2) {
    Mcu m(bare_config());
    m.an(0).drive(0, 2.0, 100);
    m.an(3).drive(0, 3.0, 100);                                  // VREF+
    m.an(2).drive(0, 1.0, 100);                                  // VREF-
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified | 0x08); // PCFG=1000: AN3/AN2 references
    write_at(m, 10, sfr::ADCON0, kFosc64 | kAdon);
    EXPECT_EQ(convert_at(m, 2000), 512);
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified | 0x01); // VREF+ = AN3, VREF- = VSS
    EXPECT_EQ(convert_at(m, 3000), 682);                         // 2/3 of 1024
    m.adc().set_supply(4.0, 0.0);
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified); // VDD/VSS
    EXPECT_EQ(convert_at(m, 4000), 512);
}

// GO right after tracking began digitises the partial charge of CHOLD:
// V = Vin (1 - e^(-t/tau)) from 0 V, tau = CHOLD (RIC + RSS + RS).  With the
// datasheet's example source (RS = 2.5 kOhm; CHOLD 120 pF, RIC 1 kOhm, RSS
// 7 kOhm at VDD 5 V): tau = 120 pF x 10.5 kOhm = 1.26 us = 12.6 Tcy at 40 MHz,
// and its TC = -tau ln(1/2048) = 7.6246 x 1.26 us = 9.61 us.  Vin = VDD = 5 V,
// code = floor(1024 (1 - e^(-t/12.6))):
//   t =  5: e^-0.39683 = 0.67245, 1024 x 0.32755 = 335.41 -> 335
//   t = 10: e^-0.79365 = 0.45219, 1024 x 0.54781 = 560.96 -> 560
//   t = 15: e^-1.19048 = 0.30408, 1024 x 0.69592 = 712.63 -> 712
//   t = 25: e^-1.98413 = 0.13750, 1024 x 0.86250 = 883.20 -> 883
// A 4 % change of CHOLD or RSS moves these by 3 to 15 codes, one of RIC (tau
// 0.38 %) by about 1.3 codes, which takes each out of its code.
TEST(Adc, EarlyGoReadsThePartialCharge) {
    const std::pair<uint64_t, uint16_t> cases[] = {{5, 335}, {10, 560}, {15, 712}, {25, 883}};
    for (auto [t, expected] : cases) {
        Mcu m(bare_config());
        m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified);
        m.an(1).drive(0, 5.0, 2500);
        write_at(m, 1000, sfr::ADCON0, kFosc64 | 1 << 3 | kAdon); // CHOLD at 0 V since power-on
        EXPECT_EQ(convert_at(m, 1000 + t, 1), expected) << t << " Tcy after tracking began";
    }
    // The datasheet's TACQ for that source at 50 C: 2 us (TAMP) + 9.61 us
    // (TC) + 25 C x 0.05 us/C (TCOFF) = 12.86 us, 129 Tcy: settled.
    Mcu m(bare_config());
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified);
    m.an(1).drive(0, 4.5, 2500);
    write_at(m, 10, sfr::ADCON0, kFosc64 | 1 << 3 | kAdon);
    EXPECT_EQ(convert_at(m, 10 + 129, 1), code(4.5)) << "TACQ 12.86 us = 129 Tcy";
}

TEST(Adc, HoldCapacitorKeepsItsChargeWhileTheConverterIsOff) {
    Mcu m(bare_config());
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified);
    m.an(0).drive(0, 4.0, 1000);
    write_at(m, 10, sfr::ADCON0, kFosc64 | kAdon);
    m.run_until(2000);
    EXPECT_NEAR(m.adc().hold_voltage(), 4.0, 1e-9);
    write_at(m, 2000, sfr::ADCON0, kFosc64);
    m.an(0).drive(m.now(), 1.0, 1000);
    m.run_until(100000);
    EXPECT_NEAR(m.adc().hold_voltage(), 4.0, 1e-9);
    // Setting ADON and GO in one write converts the charge left on CHOLD.
    write_at(m, 100000, sfr::ADCON0, kFosc64 | kAdon | kGo);
    m.run_until(100000 + m.adc().conversion_cycles());
    EXPECT_EQ(result(m), code(4.0));
}

// A function-of-time input: after settling the capacitor lags a ramp by
// tau, so it reads the ramp's value tau earlier.  RS = 10 kOhm: tau = 120 pF
// x (1 + 7 + 10) kOhm = 2.16 us = 21.6 Tcy.  The ramp is followed exactly,
// so the hold voltage is asserted to 1 uV (0.01 Tcy of lag); a 4 % change of
// RIC moves it by 4.8 uV, one of CHOLD by 86 uV.
TEST(Adc, ContinuousInputIsFollowedWithTheRcLag) {
    Mcu m(bare_config());
    const double rs = 10000;
    const double slope = 1e-4; // V per Tcy
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified);
    m.an(0).drive(
        0, [=](uint64_t c) { return slope * static_cast<double>(c); }, rs);
    write_at(m, 10, sfr::ADCON0, kFosc64 | kAdon);
    m.run_until(30000);
    EXPECT_NEAR(m.adc().hold_voltage(), 1e-4 * (30000 - 21.6), 1e-6); // 2.99784 V
    // 1e-4 x (40000 - 21.6) = 3.99784 V: 818.76 LSb.
    EXPECT_EQ(convert_at(m, 40000), 818);
}

// A curved input (a sine of 20 us period, 17 RC time constants) against a
// fine integration of the RC: the pieces halve until straight, so the only
// error left is the wave's sampling at whole cycles (0.2 mV here).  The
// reference integrates tau = 120 pF x (1 + 7 + 2) kOhm = 1.2 us = 12 Tcy.
TEST(Adc, CurvedInputIsFollowedLikeAFineIntegration) {
    Mcu m(bare_config());
    const double rs = 2000;
    const double period = 200; // Tcy
    auto wave = [=](double c) { return 2.5 + 2.0 * std::sin(2 * M_PI * c / period); };
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified);
    m.an(0).drive(
        0, [=](uint64_t c) { return wave(static_cast<double>(c)); }, rs);
    write_at(m, 10, sfr::ADCON0, kFosc64 | kAdon);
    const uint64_t end = 1037;
    m.run_until(end);
    const double tau = 12.0; // Tcy
    double v = 0, dt = 1e-3;
    for (double c = 10; c < static_cast<double>(end); c += dt)
        v += (wave(c + dt / 2) - v) * dt / tau;
    EXPECT_NEAR(m.adc().hold_voltage(), v, 5e-4);
}

// An input given in closed form, piece by piece (decisions A12): a ramp plus
// an exponential of lambda = 40 Tcy until cycle 300, then one whose lambda
// is the capacitor's own tau, 12 Tcy (RS = 2 kOhm as above: the formula's
// limit case).  It is followed exactly: the hold voltage, read at cycles in
// both pieces and at their border, against a fine exponential-midpoint
// integration of the RC (error some 1e-9 V at 0.01 Tcy steps), to 1e-7 V,
// and without sampling the wave.
TEST(Adc, PiecesAreFollowedExactly) {
    Mcu m(bare_config());
    const AnalogNet::Piece first{0, 300, 1.0, 2e-3, 1.5, 40}, second{300, kNever, 3.0, -1e-3, -0.8, 12};
    auto value = [=](double c) {
        const AnalogNet::Piece &p = c < 300 ? first : second;
        double s = c - static_cast<double>(p.origin);
        return p.a + p.b * s + p.k * std::exp(-s / p.lambda);
    };
    m.bus().write(sfr::ADCON1, kAdcs2 | kRightJustified);
    m.an(0).drive(
        0, [=](uint64_t c) { return value(static_cast<double>(c)); }, 2000,
        [=](uint64_t c) { return c < 300 ? first : second; });
    write_at(m, 10, sfr::ADCON0, kFosc64 | kAdon);
    const double tau = 12.0, dt = 1e-2;
    double v = 0, c = 10;
    for (uint64_t read : {40, 299, 300, 301, 312, 330, 400}) {
        for (; c < static_cast<double>(read) - dt / 2; c += dt)
            v += (value(c + dt / 2) - v) * (1 - std::exp(-dt / tau));
        m.run_until(read);
        EXPECT_NEAR(m.adc().hold_voltage(), v, 1e-7) << "at " << read;
    }
    EXPECT_EQ(m.adc().wave_evaluations(), 0u);
    EXPECT_EQ(m.adc().closed_pieces(), 7u);
}
