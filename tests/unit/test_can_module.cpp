// Register-level tests of the CAN module: MCUs without firmware on one
// can::Bus (a System), registers written at chosen cycles.  At 40 MHz a Tcy
// is 100 ns; the bus runs at 1 Mbit/s, so one bit is 10 Tcy.
#include "mcu/system.h"
#include "pic18/sfr_map.h"

#include <gtest/gtest.h>

using namespace pic18;
namespace b = pic18::bits;

namespace {

constexpr uint64_t kBitNs = 1000, kBitTcy = 10;

struct Net {
    System sys;
    std::vector<Mcu *> m;
    explicit Net(int nodes) {
        for (int i = 0; i < nodes; ++i)
            m.push_back(&sys.add(McuConfig{"mcu" + std::to_string(i), 40e6, true}, nullptr));
        sys.enable_can(kBitNs);
    }
    void at(uint64_t cycle) { sys.run_until(cycle); }
    void write(int node, uint16_t addr, uint8_t v) { m[node]->bus().write(addr, v); }
    uint8_t read(int node, uint16_t addr) { return m[node]->bus().read(addr); }
    // The cycle at which `pred` first holds, checking every cycle up to `limit`.
    template <class P> uint64_t when(P pred, uint64_t limit) {
        for (uint64_t c = sys.now(); c <= limit; ++c) {
            at(c);
            if (pred())
                return c;
        }
        return kNever;
    }
};

// 1 Mbit/s at 40 MHz: BRP=1 (TQ = 4 Tosc = 100 ns), 10 TQ = sync 1 +
// PRSEG 3 + SEG1PH 3 + SEG2PH 3; SJW 1.
void configure(Net &n, int node) {
    n.write(node, sfr::BRGCON1, 0x01);
    n.write(node, sfr::BRGCON2, 0x80 | (2 << 3) | 2);
    n.write(node, sfr::BRGCON3, 0x02);
}

void normal(Net &n, int node) {
    configure(n, node);
    n.write(node, sfr::CANCON, 0x00);
}

// A standard frame into TXBn (n = 0..2) through its own addresses.
void load_std(Net &n, int node, int txb, uint16_t id, std::vector<uint8_t> data) {
    uint16_t base = sfr::TXB0CON - 0x10 * txb;
    n.write(node, base + 1, static_cast<uint8_t>(id >> 3));
    n.write(node, base + 2, static_cast<uint8_t>((id & 7) << 5));
    n.write(node, base + 5, static_cast<uint8_t>(data.size()));
    for (size_t k = 0; k < data.size(); ++k)
        n.write(node, static_cast<uint16_t>(base + 6 + k), data[k]);
}

void request(Net &n, int node, int txb, uint8_t pri = 0) {
    n.write(node, sfr::TXB0CON - 0x10 * txb, static_cast<uint8_t>(1u << b::TXB0CON::TXREQ | pri));
}

uint8_t opmode(Net &n, int node) { return n.read(node, sfr::CANSTAT) >> b::CANSTAT::OPMODE; }
bool rx0_full(Net &n, int node) { return n.read(node, sfr::RXB0CON) >> b::RXB0CON::RXFUL & 1; }

// Receive every frame into RXB0 (RXM=11).
void receive_all(Net &n, int node) { n.write(node, sfr::RXB0CON, 3u << b::RXB0CON::RXM); }

} // namespace

TEST(CanModule, ResetsInConfigurationModeAndFollowsReqop) {
    Net n(1);
    EXPECT_EQ(n.read(0, sfr::CANCON), 0x80);
    EXPECT_EQ(opmode(n, 0), 4);
    configure(n, 0);
    for (uint8_t mode : {0, 3, 2, 1, 4, 0}) {
        n.write(0, sfr::CANCON, static_cast<uint8_t>(mode << b::CANCON::REQOP));
        EXPECT_EQ(opmode(n, 0), mode);
    }
    EXPECT_EQ(n.m[0]->can().bit_ps(), kBitNs * 1000);
}

TEST(CanModule, BitTimingFiltersAndMasksTakeWritesOnlyInConfigurationMode) {
    Net n(1);
    configure(n, 0);
    n.write(0, sfr::RXF0SIDH, 0x24);
    n.write(0, sfr::RXM0SIDH, 0xFF);
    n.write(0, sfr::CANCON, 0x00);
    n.write(0, sfr::BRGCON1, 0x3F);
    n.write(0, sfr::RXF0SIDH, 0x11);
    n.write(0, sfr::RXM0SIDH, 0x00);
    EXPECT_EQ(n.read(0, sfr::BRGCON1), 0x01);
    EXPECT_EQ(n.read(0, sfr::RXF0SIDH), 0x24);
    EXPECT_EQ(n.read(0, sfr::RXM0SIDH), 0xFF);
}

// The bus node takes BRGCON1-3 when the module leaves configuration mode.
// TQ = 2(BRP+1)/Fosc = (BRP+1) x 50 ns at 40 MHz.  configure(): BRP 1, TQ
// 100 ns, 1 + 3 + 3 + 3 = 10 TQ = 1 us, sample after sync + PRSEG + SEG1PH
// = 7 TQ = 700 ns (70 %), SJW 1 TQ = 100 ns.  Node 1: SJW 2, BRP 3 (TQ 200
// ns), PRSEG 2, SEG1PH 5, SEG2PH 4: 12 TQ = 2.4 us, sample at 8 TQ = 1.6 us,
// SJW 400 ns.  Until then a node has the bus's defaults (87.5 %, 1/8 bit).
TEST(CanModule, BrgconGivesTheNodesBitTimeSamplePointAndSjw) {
    Net n(2);
    can::Bus &bus = *n.sys.can_bus();
    EXPECT_EQ(bus.timing(0).sample_ns, 875u);
    normal(n, 0);
    n.write(1, sfr::BRGCON1, 1u << b::BRGCON1::SJW | 3);
    n.write(1, sfr::BRGCON2, 0x80 | (4 << 3) | 1);
    n.write(1, sfr::BRGCON3, 0x03);
    EXPECT_EQ(bus.timing(1).bit_ns, 1000u); // not before configuration mode ends
    n.write(1, sfr::CANCON, 0x00);
    can::NodeTiming t0 = bus.timing(0), t1 = bus.timing(1);
    EXPECT_EQ(t0.bit_ns, 1000u);
    EXPECT_EQ(t0.sample_ns, 700u);
    EXPECT_EQ(t0.sjw_ns, 100u);
    EXPECT_EQ(t1.bit_ns, 2400u);
    EXPECT_EQ(t1.sample_ns, 1600u);
    EXPECT_EQ(t1.sjw_ns, 400u);
    EXPECT_EQ(n.m[1]->can().bit_ps(), 2400000u);
    EXPECT_TRUE(n.m[1]->can().fault().empty());
}

// 0x123 DE AD BE EF CA FE BA BE: 113 bits SOF..EOF (5 stuff bits).  TXREQ at
// cycle 1000 (100 us, a bit boundary): SOF after the next sample point, at
// 101 us = cycle 1010.  The receiver's RXFUL rises at the 6th EOF bit's end,
// 112 bits later; the transmitter's TXB0IF at the 7th, 113 bits later.
TEST(CanModule, EightByteFrameArrivesAfterItsBitCount) {
    Net n(2);
    normal(n, 0);
    normal(n, 1);
    receive_all(n, 1);
    load_std(n, 0, 0, 0x123, {0xDE, 0xAD, 0xBE, 0xEF, 0xCA, 0xFE, 0xBA, 0xBE});
    n.at(1000);
    request(n, 0, 0);
    const uint64_t sof = 1010;
    EXPECT_EQ(n.when([&] { return rx0_full(n, 1); }, 5000), sof + 112 * kBitTcy);
    EXPECT_TRUE(n.m[1]->irq().flag(Irq::RXB0));
    EXPECT_EQ(n.when([&] { return n.m[0]->irq().flag(Irq::TXB0); }, 5000), sof + 113 * kBitTcy);
    EXPECT_EQ(n.read(0, sfr::TXB0CON) & (1u << b::TXB0CON::TXREQ), 0);
    EXPECT_EQ(n.read(1, sfr::RXB0SIDH), 0x24);
    EXPECT_EQ(n.read(1, sfr::RXB0SIDL), 0x60);
    EXPECT_EQ(n.read(1, sfr::RXB0DLC), 8);
    EXPECT_EQ(n.read(1, sfr::RXB0D0), 0xDE);
    EXPECT_EQ(n.read(1, sfr::RXB0D7), 0xBE);
    EXPECT_EQ(n.m[0]->can().stats().sent, 1u);
    EXPECT_EQ(n.m[1]->can().stats().received, 1u);
}

// Both request at the same cycle; 0x080 wins, 0x100 sets TXLARB and follows
// after the 3-bit intermission.
TEST(CanModule, LowerIdentifierWinsTheLoserSetsTxlarbAndRetries) {
    Net n(3);
    for (int i = 0; i < 3; ++i)
        normal(n, i);
    receive_all(n, 2);
    load_std(n, 0, 0, 0x100, {1});
    load_std(n, 1, 0, 0x080, {2});
    n.at(1000);
    request(n, 0, 0);
    request(n, 1, 0);
    uint64_t first = n.when([&] { return rx0_full(n, 2); }, 5000);
    EXPECT_EQ(n.read(2, sfr::RXB0SIDH), 0x080 >> 3);
    EXPECT_TRUE(n.read(0, sfr::TXB0CON) >> b::TXB0CON::TXLARB & 1);
    EXPECT_TRUE(n.read(0, sfr::TXB0CON) >> b::TXB0CON::TXREQ & 1);
    n.write(2, sfr::RXB0CON, 3u << b::RXB0CON::RXM); // RXFUL cleared
    uint64_t second = n.when([&] { return rx0_full(n, 2); }, 10000);
    EXPECT_EQ(n.read(2, sfr::RXB0SIDH), 0x100 >> 3);
    // Both are 1-byte frames: the second ends one frame plus intermission later.
    can::Frame f{0x100, false, false, 1, {1}};
    EXPECT_EQ(second - first, (can::frame_length_bits(f) + 3) * kBitTcy);
    EXPECT_EQ(n.m[0]->can().stats().lost_arbitration, 1u);
}

// No receiver acknowledges: ACK errors raise TEC by 8 up to 128, where an
// error-passive transmitter's ACK errors no longer count.
TEST(CanModule, LoneTransmitterClimbsToErrorPassiveAndStaysAt128) {
    Net n(1);
    normal(n, 0);
    n.write(0, sfr::PIE3, 1u << b::PIE3::ERRIE);
    load_std(n, 0, 0, 0x123, {0x55});
    request(n, 0, 0);
    uint64_t warn = n.when([&] { return n.read(0, sfr::COMSTAT) >> b::COMSTAT::TXWARN & 1; }, 100000);
    EXPECT_EQ(n.read(0, sfr::TXERRCNT), 96);
    EXPECT_EQ(n.read(0, sfr::COMSTAT) & 0x3F, (1u << b::COMSTAT::TXWARN) | (1u << b::COMSTAT::EWARN));
    EXPECT_TRUE(n.m[0]->irq().flag(Irq::ERR));
    EXPECT_EQ(n.read(0, sfr::CANSTAT) >> b::CANSTAT::ICODE & 7, 1); // error
    n.write(0, sfr::PIR3, 0);
    uint64_t passive = n.when([&] { return n.read(0, sfr::COMSTAT) >> b::COMSTAT::TXBP & 1; }, 100000);
    EXPECT_GT(passive, warn);
    EXPECT_EQ(n.read(0, sfr::TXERRCNT), 128);
    EXPECT_TRUE(n.m[0]->irq().flag(Irq::ERR));
    EXPECT_TRUE(n.read(0, sfr::TXB0CON) >> b::TXB0CON::TXERR & 1);
    EXPECT_TRUE(n.m[0]->irq().flag(Irq::IRX));
    n.at(passive + 100000);
    EXPECT_EQ(n.read(0, sfr::TXERRCNT), 128);
    EXPECT_EQ(n.read(0, sfr::COMSTAT) >> b::COMSTAT::TXBO & 1, 0);
    EXPECT_EQ(n.m[0]->can().counters().state, can::ErrorState::Passive);
}

// Every sample node 0 takes inside a frame is inverted until 150 us: its own
// bits come back wrong and TEC climbs to bus-off (TXBO) at 116 us; COMSTAT,
// ERRIF and ICODE show each step.  It needs 128 runs of 11 recessive bits
// (14080 Tcy) to come back with TEC and REC 0, and then sends its frame.
TEST(CanModule, BitErrorsDriveBusOffAndRecoveryTakes128x11RecessiveBits) {
    Net n(2);
    n.sys.can_bus()->add_fault(can::parse_fault("bitflip:p=1:seed=1:node=0:to=150us"));
    normal(n, 0);
    normal(n, 1);
    receive_all(n, 1);
    n.write(0, sfr::PIE3, 1u << b::PIE3::ERRIE);
    load_std(n, 0, 0, 0x123, {0x55});
    request(n, 0, 0);
    auto comstat = [&] { return n.read(0, sfr::COMSTAT); };
    auto step = [&](unsigned bit) {
        uint64_t c = n.when([&] { return comstat() >> bit & 1; }, 40000);
        EXPECT_TRUE(n.m[0]->irq().flag(Irq::ERR)) << bit;
        EXPECT_EQ(n.read(0, sfr::CANSTAT) >> b::CANSTAT::ICODE & 7, 1) << bit;
        n.write(0, sfr::PIR3, 0);
        return c;
    };
    uint64_t warn = step(b::COMSTAT::TXWARN);
    EXPECT_GE(n.read(0, sfr::TXERRCNT), 96);
    uint64_t passive = step(b::COMSTAT::TXBP);
    EXPECT_GE(n.read(0, sfr::TXERRCNT), 128);
    uint64_t off = step(b::COMSTAT::TXBO);
    // Cell c is [c, c + 1) us = [10 c, 10 c + 10) Tcy; node 0 leaves
    // configuration at 0 and its SOF fills cell 1.  It reads SOF recessive:
    // a bit error (rule 3, TEC 8); in its active flag (cells 2..7) it reads
    // every bit recessive, 8 each (rule 4): 56.  Node 1 finds a stuff error
    // at the 6th dominant bit (cell 6) and flags over 7..12; node 0 reads
    // that as the first five bits of its delimiter and the idle cell 13 as
    // dominant: a form error (64), its flag 14..19: 72, 80, 88, 96 at the
    // end of cell 17, TXWARN at 18 us = 180 Tcy.  Then 104, 112; node 1's
    // flag for the form error it found in cell 14 (15..20) again passes for
    // a delimiter, cell 21 is a form error (120), and the flag's first bit
    // (cell 22) makes 128: TXBP at 23 us = 230 Tcy.  That flag (it began
    // error-active) goes on to 168 (cell 27); node 1's next flag (23..28)
    // passes for a delimiter, cell 29 is a form error (176) and, error-
    // passive now, node 0 sends a passive flag: nobody drives dominant any
    // more.  It reads the idle bus as 6 equal dominant bits (30..35), then
    // waits for a recessive one that never comes: every 8th dominant bit
    // costs 8 (rule 6), cells 43, 51, ..., the 10th (256) in cell 115:
    // TXBO at 116 us = 1160 Tcy.
    EXPECT_EQ(warn, 180u);
    EXPECT_EQ(passive, 230u);
    EXPECT_EQ(off, 1160u);
    EXPECT_EQ(n.read(0, sfr::TXERRCNT), 255);
    EXPECT_TRUE(n.read(0, sfr::TXB0CON) >> b::TXB0CON::TXERR & 1);
    EXPECT_EQ(n.m[0]->can().counters().state, can::ErrorState::BusOff);
    uint64_t back = n.when([&] { return !(comstat() >> b::COMSTAT::TXBO & 1); }, 100000);
    EXPECT_EQ(back - off, 128 * 11 * kBitTcy);
    EXPECT_EQ(n.read(0, sfr::TXERRCNT), 0);
    EXPECT_EQ(n.read(0, sfr::RXERRCNT), 0);
    EXPECT_EQ(comstat() & 0x3F, 0);
    uint64_t rx = n.when([&] { return rx0_full(n, 1); }, 100000);
    // Back on the bus at a bit boundary with the frame pending: SOF at once.
    can::Frame f{0x123, false, false, 1, {0x55}};
    EXPECT_EQ(rx, back + (can::frame_length_bits(f) - 1) * kBitTcy);
    EXPECT_EQ(n.read(1, sfr::RXB0D0), 0x55);
}

TEST(CanModule, WindowMapsTheSelectedBufferAt0xF60) {
    Net n(1);
    const std::pair<uint8_t, uint16_t> kWin[] = {
        {5, sfr::RXB1CON}, {4, sfr::TXB0CON}, {3, sfr::TXB1CON}, {2, sfr::TXB2CON}};
    for (auto [win, base] : kWin) {
        n.write(0, sfr::CANCON, static_cast<uint8_t>(0x80 | win << b::CANCON::WIN));
        n.write(0, sfr::RXB0SIDH, static_cast<uint8_t>(0x40 + win)); // through the window
        EXPECT_EQ(n.read(0, static_cast<uint16_t>(base + 1)), base == sfr::RXB1CON ? 0 : 0x40 + win) << +win;
    }
    n.write(0, sfr::CANCON, 0x80 | 4 << b::CANCON::WIN);
    n.write(0, sfr::RXB0CON, 0x03); // TXB0CON: TXPRI=3
    EXPECT_EQ(n.read(0, sfr::TXB0CON), 0x03);
    n.write(0, sfr::CANCON, 0x80 | 1 << b::CANCON::WIN); // 001: RXB0
    EXPECT_EQ(n.read(0, sfr::RXB0SIDH), 0x00);
    n.write(0, sfr::CANCON, 0x80);
    EXPECT_EQ(n.read(0, sfr::RXB0SIDH), 0x00);
}

TEST(CanModule, IcodeShowsTheHighestPriorityEnabledSource) {
    Net n(1);
    n.write(0, sfr::PIE3, 0xFF);
    const std::pair<uint8_t, uint8_t> kOrder[] = {{b::PIR3::ERRIF, 1},  {b::PIR3::TXB2IF, 2}, {b::PIR3::TXB1IF, 3},
                                                  {b::PIR3::TXB0IF, 4}, {b::PIR3::RXB1IF, 5}, {b::PIR3::RXB0IF, 6},
                                                  {b::PIR3::WAKIF, 7}};
    uint8_t all = 0;
    for (auto [bit, code] : kOrder)
        all |= static_cast<uint8_t>(1u << bit);
    n.write(0, sfr::PIR3, all);
    for (auto [bit, code] : kOrder) {
        EXPECT_EQ(n.read(0, sfr::CANSTAT) >> b::CANSTAT::ICODE & 7, code);
        all &= static_cast<uint8_t>(~(1u << bit));
        n.write(0, sfr::PIR3, all);
    }
    EXPECT_EQ(n.read(0, sfr::CANSTAT) >> b::CANSTAT::ICODE & 7, 0);
    n.write(0, sfr::PIR3, 1u << b::PIR3::TXB0IF | 1u << b::PIR3::ERRIF);
    n.write(0, sfr::PIE3, 1u << b::PIE3::TXB0IE); // a disabled source does not show
    EXPECT_EQ(n.read(0, sfr::CANSTAT) >> b::CANSTAT::ICODE & 7, 4);
    EXPECT_EQ(n.read(0, sfr::CANSTATRO1), n.read(0, sfr::CANSTAT));
}

// RXF0 = 0x123 exactly (mask 0x7FF) into RXB0; RXF2 = 0x2x0 with mask 0x70F
// into RXB1; RXF3 extended 0x1ABCDE00 with its low byte masked off.
TEST(CanModule, FiltersAndMasksAcceptExactlyWhatTheyShould) {
    Net n(2);
    normal(n, 0);
    auto put = [&](uint16_t at, uint32_t sid, uint32_t eid, bool ext) {
        n.write(1, at, static_cast<uint8_t>(sid >> 3));
        n.write(1, at + 1, static_cast<uint8_t>((sid & 7) << 5 | (ext ? 8 : 0) | (eid >> 16 & 3)));
        n.write(1, at + 2, static_cast<uint8_t>(eid >> 8));
        n.write(1, at + 3, static_cast<uint8_t>(eid));
    };
    configure(n, 1);
    put(sfr::RXF0SIDH, 0x123, 0, false);
    put(sfr::RXF1SIDH, 0x7FF, 0, true); // an extended filter: no standard frame matches it
    put(sfr::RXM0SIDH, 0x7FF, 0, false);
    put(sfr::RXF2SIDH, 0x200, 0, false);
    put(sfr::RXF3SIDH, 0x1ABCDE00 >> 18, 0x1ABCDE00 & 0x3FFFF, true);
    put(sfr::RXF4SIDH, 0x7FF, 0, false);
    put(sfr::RXF5SIDH, 0x7FF, 0, false);
    put(sfr::RXM1SIDH, 0x70F, 0x3FF00, false);
    n.write(1, sfr::CANCON, 0x00);
    struct Case {
        uint32_t id;
        bool ext;
        int buffer; // 0, 1 or -1: rejected
        int filhit;
    };
    const Case kCases[] = {
        {0x123, false, 0, 0},     {0x122, false, -1, 0},     {0x2F0, false, 1, 2}, {0x2F1, false, -1, 0},
        {0x1ABCDE55, true, 1, 3}, {0x1ABCDF55, true, -1, 0}, {0x123, true, -1, 0}, {0x7FF, false, 1, 4},
    };
    uint64_t t = 1000;
    for (const Case &c : kCases) {
        n.write(0, sfr::TXB0SIDH, static_cast<uint8_t>((c.ext ? c.id >> 18 : c.id) >> 3));
        n.write(0, sfr::TXB0SIDL,
                static_cast<uint8_t>(((c.ext ? c.id >> 18 : c.id) & 7) << 5 | (c.ext ? 8 | (c.id >> 16 & 3) : 0)));
        n.write(0, sfr::TXB0EIDH, static_cast<uint8_t>(c.id >> 8));
        n.write(0, sfr::TXB0EIDL, static_cast<uint8_t>(c.id));
        n.write(0, sfr::TXB0DLC, 0);
        request(n, 0, 0);
        t += 2000;
        n.at(t);
        uint8_t rx0 = n.read(1, sfr::RXB0CON), rx1 = n.read(1, sfr::RXB1CON);
        EXPECT_EQ(rx0 >> 7, c.buffer == 0) << std::hex << c.id;
        EXPECT_EQ(rx1 >> 7, c.buffer == 1) << std::hex << c.id;
        if (c.buffer == 0)
            EXPECT_EQ(rx0 & 1, c.filhit);
        if (c.buffer == 1)
            EXPECT_EQ(rx1 & 7, c.filhit) << std::hex << c.id;
        n.write(1, sfr::RXB0CON, 0);
        n.write(1, sfr::RXB1CON, 0);
    }
    EXPECT_EQ(n.read(0, sfr::TXERRCNT), 0); // every frame was acknowledged
}

// Three frames into a receiver that reads none: with RXB0DBEN the second
// rolls over into RXB1 (FILHIT 000) and the third is lost (RXB1OVFL); without
// it the second is lost (RXB0OVFL).  Both raise ERRIF.
TEST(CanModule, Rxb0OverflowRollsIntoRxb1WithDoubleBufferingAndSetsTheFlagWithout) {
    for (bool dben : {true, false}) {
        Net n(2);
        normal(n, 0);
        normal(n, 1);
        n.write(1, sfr::RXB0CON, static_cast<uint8_t>(3u << b::RXB0CON::RXM | (dben ? 1u << b::RXB0CON::RXB0DBEN : 0)));
        for (int k = 0; k < 3; ++k) {
            load_std(n, 0, 0, static_cast<uint16_t>(0x100 + k), {static_cast<uint8_t>(k)});
            request(n, 0, 0);
            n.at(n.sys.now() + 1000);
        }
        EXPECT_EQ(n.read(1, sfr::RXB0D0), 0);
        uint8_t comstat = n.read(1, sfr::COMSTAT);
        if (dben) {
            EXPECT_EQ(n.read(1, sfr::RXB1CON) >> 7, 1);
            EXPECT_EQ(n.read(1, sfr::RXB1CON) & 7, 0);
            EXPECT_EQ(n.read(1, sfr::RXB1D0), 1);
            EXPECT_EQ(comstat & 0xC0, 1u << b::COMSTAT::RXB1OVFL);
        } else {
            EXPECT_EQ(n.read(1, sfr::RXB1CON) >> 7, 0);
            EXPECT_EQ(comstat & 0xC0, 1u << b::COMSTAT::RXB0OVFL);
        }
        EXPECT_TRUE(n.m[1]->irq().flag(Irq::ERR));
        EXPECT_EQ(n.m[1]->can().stats().overflows, dben ? 1u : 2u);
        n.write(1, sfr::COMSTAT, 0x00); // firmware clears the overflow flags
        EXPECT_EQ(n.read(1, sfr::COMSTAT) & 0xC0, 0);
    }
}

// Three buffers requested together leave in TXPRI order, equal TXPRI from
// the higher buffer number.
TEST(CanModule, PendingBuffersLeaveByTxpriThenBufferNumber) {
    Net n(2);
    normal(n, 0);
    normal(n, 1);
    n.write(1, sfr::RXB0CON, 3u << b::RXB0CON::RXM);
    load_std(n, 0, 0, 0x010, {});
    load_std(n, 0, 1, 0x011, {});
    load_std(n, 0, 2, 0x012, {});
    n.at(1000);
    request(n, 0, 0, 3);
    request(n, 0, 1, 1);
    request(n, 0, 2, 1);
    std::vector<int> order;
    for (int k = 0; k < 3; ++k) {
        n.when([&] { return rx0_full(n, 1); }, 20000);
        order.push_back(n.read(1, sfr::RXB0SIDL) >> 5);
        n.write(1, sfr::RXB0CON, 3u << b::RXB0CON::RXM);
    }
    EXPECT_EQ(order, (std::vector<int>{0, 2, 1})); // 0x010, 0x012, 0x011
}

// ABAT aborts what is not on the bus yet; the frame on the bus completes.
TEST(CanModule, AbatAbortsPendingBuffersButNotTheFrameOnTheBus) {
    Net n(2);
    normal(n, 0);
    normal(n, 1);
    receive_all(n, 1);
    load_std(n, 0, 0, 0x010, {1, 2, 3});
    load_std(n, 0, 1, 0x011, {});
    n.at(1000);
    request(n, 0, 0, 3);
    request(n, 0, 1, 0);
    n.at(1100); // TXB0 is on the bus
    n.write(0, sfr::CANCON, 1u << b::CANCON::ABAT);
    EXPECT_EQ(n.read(0, sfr::TXB1CON), 1u << b::TXB0CON::TXABT);
    n.at(3000);
    EXPECT_EQ(n.read(0, sfr::TXB0CON), 0x03); // sent (TXPRI 3 kept), not aborted
    EXPECT_EQ(n.m[0]->can().stats().sent, 1u);
    EXPECT_EQ(n.m[1]->can().stats().received, 1u);
}

// A request for configuration mode while a frame is on the bus completes
// when the frame ends.
TEST(CanModule, EnteringConfigurationModeWaitsForTheFrameOnTheBus) {
    Net n(2);
    normal(n, 0);
    normal(n, 1);
    load_std(n, 0, 0, 0x123, {0xDE, 0xAD, 0xBE, 0xEF, 0xCA, 0xFE, 0xBA, 0xBE});
    n.at(1000);
    request(n, 0, 0);
    n.at(1100);
    n.write(0, sfr::CANCON, 0x80);
    EXPECT_EQ(opmode(n, 0), 0);
    EXPECT_EQ(n.when([&] { return opmode(n, 0) == 4; }, 5000), 1010 + 113 * kBitTcy);
}

// Loopback: the frame reaches the node's own RXB0 after its 113 bits; the
// bus sees nothing.
TEST(CanModule, LoopbackReceivesItsOwnFrameAfterItsLength) {
    Net n(2);
    configure(n, 0);
    n.write(0, sfr::CANCON, 2u << b::CANCON::REQOP);
    receive_all(n, 0);
    normal(n, 1);
    receive_all(n, 1);
    load_std(n, 0, 0, 0x123, {0xDE, 0xAD, 0xBE, 0xEF, 0xCA, 0xFE, 0xBA, 0xBE});
    n.at(1000);
    request(n, 0, 0);
    EXPECT_EQ(n.when([&] { return rx0_full(n, 0); }, 5000), 1000 + 113 * kBitTcy);
    EXPECT_TRUE(n.m[0]->irq().flag(Irq::TXB0));
    EXPECT_FALSE(rx0_full(n, 1));
}

// Listen-only: frames another node acknowledges are received; a requested
// frame is never sent.
TEST(CanModule, ListenOnlyReceivesAndNeverTransmits) {
    Net n(3);
    normal(n, 0);
    normal(n, 2); // the node that acknowledges
    configure(n, 1);
    n.write(1, sfr::CANCON, 3u << b::CANCON::REQOP);
    EXPECT_EQ(opmode(n, 1), 3);
    receive_all(n, 1);
    load_std(n, 1, 0, 0x001, {});
    request(n, 1, 0);
    load_std(n, 0, 0, 0x123, {7});
    n.at(1000);
    request(n, 0, 0);
    n.at(10000);
    EXPECT_TRUE(rx0_full(n, 1));
    EXPECT_EQ(n.read(1, sfr::RXB0D0), 7);
    EXPECT_TRUE(n.read(1, sfr::TXB0CON) >> b::TXB0CON::TXREQ & 1);
    EXPECT_EQ(n.m[1]->can().stats().sent, 0u);
    EXPECT_EQ(n.m[0]->can().stats().sent, 1u);
    EXPECT_EQ(n.m[0]->can().stats().received, 0u);
}

// A lone transmitter and a node in listen-only, configuration or disable
// mode: that node neither acknowledges nor sends error flags, so the
// transmitter's ACK errors take TEC by 8 to 128 (error-passive) as if it
// were alone, and the other node's counters stay 0.  Up to the error that
// makes TEC 128 the transmitter's flags are active and break EOF: nothing
// is received.  From then on its flag is passive (recessive), so a
// listen-only node sees a valid frame (as on a real bus) and loads it; in
// configuration and disable mode nothing is loaded.  The same node in
// normal mode acknowledges: the frame is sent at once, with no error.
TEST(CanModule, NodesOffTheBusNeitherAcknowledgeNorSendErrorFlags) {
    for (uint8_t mode : {3, 4, 1, 0}) {
        Net n(2);
        normal(n, 0);
        configure(n, 1);
        receive_all(n, 1);
        n.write(1, sfr::CANCON, static_cast<uint8_t>(mode << b::CANCON::REQOP));
        ASSERT_EQ(opmode(n, 1), mode);
        load_std(n, 0, 0, 0x123, {0x55});
        request(n, 0, 0);
        const CanStats &s0 = n.m[0]->can().stats();
        if (mode == 0) {
            n.at(100000);
            EXPECT_EQ(s0.sent, 1u);
            EXPECT_EQ(s0.errors, 0u);
            EXPECT_TRUE(rx0_full(n, 1));
            continue;
        }
        uint64_t passive = n.when([&] { return n.read(0, sfr::COMSTAT) >> b::COMSTAT::TXBP & 1; }, 100000);
        EXPECT_FALSE(rx0_full(n, 1));
        n.at(100000);
        EXPECT_NE(passive, kNever) << "mode " << int(mode);
        EXPECT_EQ(n.read(0, sfr::TXERRCNT), 128) << "mode " << int(mode);
        EXPECT_EQ(s0.sent, 0u);
        EXPECT_EQ(n.read(1, sfr::RXERRCNT), 0);
        EXPECT_EQ(n.read(1, sfr::TXERRCNT), 0);
        EXPECT_EQ(rx0_full(n, 1), mode == 3) << "mode " << int(mode);
        EXPECT_EQ(n.m[1]->can().stats().received, mode == 3 ? 1u : 0u);
        if (mode == 3)
            EXPECT_EQ(n.read(1, sfr::RXB0D0), 0x55);
    }
}

// RXM 01 takes only standard frames into RXB0, 10 only extended ones
// (through the filters: all-zero masks, RXF0 standard, RXF1 extended).
TEST(CanModule, RxmSelectsStandardOrExtendedFrames) {
    for (uint8_t rxm : {1, 2}) {
        Net n(2);
        normal(n, 0);
        configure(n, 1);
        n.write(1, sfr::RXF0SIDL, 0x00); // RXF0: standard
        n.write(1, sfr::RXF1SIDL, 0x08); // RXF1: extended (EXIDEN)
        n.write(1, sfr::CANCON, 0x00);
        n.write(1, sfr::RXB0CON, static_cast<uint8_t>(rxm << b::RXB0CON::RXM));
        load_std(n, 0, 0, 0x123, {1});
        n.write(0, sfr::TXB1SIDH, 0x12);
        n.write(0, sfr::TXB1SIDL, 0x08 | 0x03); // extended, EID17:16 = 3
        n.write(0, sfr::TXB1DLC, 1);
        n.write(0, sfr::TXB1D0, 2);
        request(n, 0, 0, 3);
        n.at(2000);
        request(n, 0, 1);
        n.at(5000);
        ASSERT_TRUE(rx0_full(n, 1)) << +rxm;
        EXPECT_EQ(n.read(1, sfr::RXB0D0), rxm == 1 ? 1 : 2);
        EXPECT_EQ(n.read(1, sfr::RXB0CON) & 1, rxm == 1 ? 0 : 1); // FILHIT0: RXF0 or RXF1
        EXPECT_EQ(n.read(1, sfr::RXB0SIDL) >> b::RXB0SIDL::EXID & 1, rxm == 2);
        // RXB1's filters (RXF2-5: standard, mask 0) take the standard frame
        // RXB0 turned down, never the extended one.
        EXPECT_EQ(n.read(1, sfr::RXB1CON) >> 7, rxm == 2);
        EXPECT_EQ(n.m[1]->can().stats().received, rxm == 1 ? 1u : 2u);
    }
}

// Two buffers requested in configuration mode go out in TXPRI order when
// loopback starts, one after the other; with RXB0DBEN the second frame
// rolls over into RXB1.
TEST(CanModule, LoopbackSendsPendingBuffersInPriorityOrder) {
    Net n(1);
    configure(n, 0);
    n.write(0, sfr::RXB0CON, 1u << b::RXB0CON::RXB0DBEN);
    load_std(n, 0, 0, 0x010, {1});
    load_std(n, 0, 1, 0x011, {2});
    n.at(1000);
    request(n, 0, 0, 0);
    request(n, 0, 1, 3);
    n.write(0, sfr::CANCON, 2u << b::CANCON::REQOP);
    const uint64_t len = can::frame_length_bits(can::Frame{0x011, false, false, 1, {2}});
    EXPECT_EQ(n.when([&] { return n.m[0]->irq().flag(Irq::TXB1); }, 5000), 1000 + len * kBitTcy);
    EXPECT_FALSE(n.m[0]->irq().flag(Irq::TXB0));
    EXPECT_EQ(n.when([&] { return n.m[0]->irq().flag(Irq::TXB0); }, 5000),
              1000 + (len + can::frame_length_bits(can::Frame{0x010, false, false, 1, {1}})) * kBitTcy);
    EXPECT_EQ(n.read(0, sfr::RXB0D0), 2);
    EXPECT_EQ(n.read(0, sfr::RXB1D0), 1);
    EXPECT_EQ(n.read(0, sfr::COMSTAT) & 0xC0, 0);
}
