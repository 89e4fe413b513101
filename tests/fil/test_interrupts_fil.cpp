// Interrupt entry, priorities and lost interrupts with real firmware.
#include "fil_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace pic18;
using namespace pic18::test;

// Decision T1, from the datasheet: the instruction in progress (1 Tcy) and
// the 2-cycle forced call to the vector; not the model's own constant.
constexpr uint64_t kDatasheetLatencyTcy = 3;

// The ISR's first instruction runs 3 Tcy after the overflow, wherever
// in main's code the overflow falls, so RC0 rises a constant time after it.
TEST(InterruptsFirmware, LatencyIsConstantFromTheOverflow) {
    Mcu m(config(), firmware("latency"));
    EdgeRecorder rc0(m.pin("RC0"), "RC0");
    std::vector<TracedAccess> log;
    trace(m, log);
    m.run_until(100 * 256);
    const IsrStats &s = m.irq().stats(Vector::High);
    EXPECT_GE(s.count, 95u);
    EXPECT_EQ(s.worst_latency, kDatasheetLatencyTcy);
    uint64_t t0_write = 0;
    for (const TracedAccess &t : log)
        if (t.access.addr == sfr::T0CON && t.access.write)
            t0_write = t.cycle;
    ASSERT_GT(t0_write, 0u);
    auto rises = edge_cycles(rc0, true);
    ASSERT_GE(rises.size(), 95u);
    // Overflow k is at t0_write + 256 k (T0CON write starts the timer).
    uint64_t first_offset = rises[0] - (t0_write + 256);
    EXPECT_GE(first_offset, kDatasheetLatencyTcy);
    for (std::size_t k = 0; k < rises.size(); ++k)
        ASSERT_EQ(rises[k], t0_write + 256 * (k + 1) + first_offset) << "interrupt " << k;
    EXPECT_EQ(s.min_cycles, s.max_cycles);
}

namespace {

struct Window {
    uint64_t from, to;
};

std::vector<Window> high_windows(const EdgeRecorder &r) {
    std::vector<Window> out;
    auto rises = edge_cycles(r, true), falls = edge_cycles(r, false);
    for (std::size_t i = 0; i < std::min(rises.size(), falls.size()); ++i)
        out.push_back({rises[i], falls[i]});
    return out;
}

} // namespace

TEST(InterruptsFirmware, HighPreemptsLowAndNotTheReverse) {
    Mcu m(config(), firmware("priorities"));
    EdgeRecorder rc0(m.pin("RC0"), "RC0"), rc1(m.pin("RC1"), "RC1"), rc2(m.pin("RC2"), "RC2");
    m.run_until(40 * 256);
    auto low = high_windows(rc1), high = high_windows(rc2);
    ASSERT_GE(low.size(), 3u);
    ASSERT_GE(high.size(), 30u);
    // Timer0 keeps its period while the low ISR runs: it is preempted.
    for (uint64_t h : rc0.intervals_between_edges())
        ASSERT_EQ(h, 256u);
    std::size_t inside = 0;
    for (const Window &l : low)
        for (const Window &h : high) {
            if (h.from > l.from && h.to < l.to)
                ++inside;
            // A low ISR never starts while a high one runs.
            ASSERT_FALSE(l.from > h.from && l.from < h.to) << "low ISR started inside the high ISR at " << l.from;
        }
    EXPECT_GE(inside, 2 * low.size());
    // Each low ISR was requested inside a high one and starts after it ended.
    for (const Window &l : low) {
        auto before = std::find_if(high.rbegin(), high.rend(), [&](const Window &h) { return h.to <= l.from; });
        ASSERT_NE(before, high.rend());
        // RC2 falls before the high ISR's epilogue; then RETFIE, 3 Tcy latency
        // and the low ISR's prologue: tens of Tcy, not a Timer0 period.
        EXPECT_LT(l.from - before->to, 64u);
    }
    EXPECT_EQ(m.irq().lost(Irq::TMR0), 0u);
    EXPECT_GT(m.irq().stats(Vector::Low).worst_latency, 40u); // waited for the high ISR's busy wait
}

TEST(InterruptsFirmware, LongIsrLosesInterrupts) {
    Mcu m(config(), firmware("lost"));
    m.run_until(100 * 256);
    const IsrStats &s = m.irq().stats(Vector::High);
    // Each ISR takes > 600 Tcy: about 1 in 3 overflows is served, the others
    // find TMR0IF still set.
    EXPECT_GT(m.irq().lost(Irq::TMR0), 0u);
    EXPECT_GT(s.min_cycles, 600u);
    uint64_t raised = m.irq().raised(Irq::TMR0);
    EXPECT_NEAR(static_cast<double>(raised), 100.0, 1.0);
    EXPECT_LE(s.count + m.irq().lost(Irq::TMR0), raised);
    EXPECT_GE(s.count + m.irq().lost(Irq::TMR0) + 1, raised);
}

TEST(InterruptsFirmware, ShortIsrLosesNone) {
    Mcu m(config(), firmware("lost_short"));
    m.run_until(100 * 256);
    EXPECT_EQ(m.irq().lost(Irq::TMR0), 0u);
    EXPECT_GE(m.irq().stats(Vector::High).count, 99u);
}

TEST(FirmwareInstances, TwoInstancesKeepSeparateState) {
    auto fw = firmware("instance_state");
    Mcu a(config(true, "a"), fw), b(config(true, "b"), fw);
    a.run_until(10 * 256 + 100);
    b.run_until(30 * 256 + 100);
    a.run_until(20 * 256 + 100);
    EXPECT_EQ(a.bus().get(sfr::LATB), 20);
    EXPECT_EQ(b.bus().get(sfr::LATB), 30);
}

namespace {

// The mapping holding a host address, from /proc/self/maps: its permissions
// and the inode of the file it maps.
std::pair<std::string, std::string> mapping_of(const void *address) {
    auto a = reinterpret_cast<uintptr_t>(address);
    std::ifstream maps("/proc/self/maps");
    for (std::string line; std::getline(maps, line);) {
        std::istringstream in(line);
        std::string range, perms, offset, dev, inode;
        in >> range >> perms >> offset >> dev >> inode;
        uintptr_t from = std::stoull(range.substr(0, range.find('-')), nullptr, 16);
        uintptr_t to = std::stoull(range.substr(range.find('-') + 1), nullptr, 16);
        if (from <= a && a < to)
            return {perms, inode};
    }
    return {};
}

} // namespace

// Each instance has its own globals (above) but the instances of one
// firmware run one copy of its code: their code pages map one file.
TEST(FirmwareInstances, TwoInstancesRunOneCopyOfTheCode) {
    auto fw = firmware("instance_state");
    Mcu a(config(true, "a"), fw), b(config(true, "b"), fw);
    auto main_a = reinterpret_cast<const void *>(a.firmware()->main());
    auto main_b = reinterpret_cast<const void *>(b.firmware()->main());
    ASSERT_NE(main_a, main_b);
    auto [perms_a, file_a] = mapping_of(main_a);
    auto [perms_b, file_b] = mapping_of(main_b);
    EXPECT_EQ(perms_a, "r-xp");
    EXPECT_EQ(perms_b, "r-xp");
    EXPECT_EQ(file_a, file_b);
    auto [data_perms, data_a] = mapping_of(a.firmware()->clock());
    EXPECT_NE(data_a, file_a) << "the runtime area is each instance's own";
}

// More instances than dlmopen's 16 namespaces, each with its own count.
TEST(FirmwareInstances, TwentyInstancesOfOneFirmware) {
    auto fw = firmware("instance_state");
    std::vector<std::unique_ptr<Mcu>> mcus;
    for (int i = 0; i < 20; ++i)
        mcus.push_back(std::make_unique<Mcu>(config(true, "m" + std::to_string(i)), fw));
    for (int i = 0; i < 20; ++i)
        mcus[i]->run_until((i + 1) * 256 + 100);
    for (int i = 0; i < 20; ++i)
        EXPECT_EQ(mcus[i]->bus().get(sfr::LATB), i + 1) << "instance " << i;
}

namespace {

std::string fault_of(const char *fw) {
    Mcu m(config(), firmware(fw));
    try {
        m.run_until(1000);
    } catch (const SimError &e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(FirmwareFaults, PointerFromADataAddressIsReported) {
    EXPECT_NE(fault_of("bad_pointer_absolute").find("pointer made from a PIC18 data address"), std::string::npos);
}

TEST(FirmwareFaults, PointerOutsideSfrSpaceIsReported) {
    EXPECT_NE(fault_of("bad_pointer_outside").find("outside SFR space"), std::string::npos);
}

TEST(FirmwarePointers, ComputedPointersReachTheRegisters) {
    Mcu m(config(), firmware("sfr_pointer"));
    std::vector<TracedAccess> log;
    trace(m, log);
    m.run_until(2000);
    EXPECT_EQ(m.bus().get(sfr::LATC), 0x5A);
    EXPECT_EQ(m.bus().get(sfr::LATB), 0xA5);
    EXPECT_EQ(m.timer0().count(), 0x1234);
    auto h = std::find_if(log.begin(), log.end(), [](const TracedAccess &t) { return t.access.addr == sfr::TMR0H; });
    auto l = std::find_if(log.begin(), log.end(), [](const TracedAccess &t) { return t.access.addr == sfr::TMR0L; });
    ASSERT_NE(h, log.end());
    ASSERT_NE(l, log.end());
    EXPECT_LT(h - log.begin(), l - log.begin()); // high byte first through a pointer too
}

// Decisions J3: the idle `while (1);` (one check per iteration, no SFR
// read) is parked over windows with nothing due: its fiber is not resumed,
// and the edges, the ISR statistics and the cycles skipped are those of the
// fiber run window by window.  Timer0 at 1:256 overflows every 65 536 Tcy;
// 430-Tcy windows (the CAN bit-time cap) leave about 150 quiet windows
// between overflows.
struct Windowed {
    std::vector<uint64_t> edges;
    IsrStats high;
    uint64_t skipped, resumes, parked, now, tmr2_flags;
};

Windowed run_windowed(const std::string &fw, uint64_t window, uint64_t cycles, bool spin_ff = true) {
    Mcu m(config(spin_ff), firmware(fw));
    EdgeRecorder rc0(m.pin("RC0"), "RC0");
    for (uint64_t end = window; end <= cycles; end += window)
        m.run_until(end);
    return {edge_cycles(rc0, true),   m.irq().stats(Vector::High), m.spin_skipped_cycles(),
            m.fiber_resumes(),        m.parked_windows(),          m.now(),
            m.irq().raised(Irq::TMR2)};
}

TEST(SpinParking, IdleLoopParksAndChangesNothing) {
    Windowed parked = run_windowed("t0_toggle_ps256", 430, 2'000'000);
    Windowed stepped = run_windowed("t0_toggle_ps256", 430, 2'000'000, false);
    EXPECT_GT(parked.parked, parked.resumes); // most windows: 2 000 000 / 430 = 4 651
    EXPECT_EQ(stepped.parked, 0u);
    EXPECT_EQ(parked.edges, stepped.edges);
    EXPECT_GE(parked.edges.size(), 15u); // a rise every 2 x 65 536 Tcy
    EXPECT_EQ(parked.high.count, stepped.high.count);
    EXPECT_EQ(parked.high.worst_latency, kDatasheetLatencyTcy);
    EXPECT_EQ(parked.high.total_cycles, stepped.high.total_cycles);
    EXPECT_EQ(parked.now, stepped.now);
}

// Events that raise no interrupt happen inside parked windows: Timer2's
// flag every 100 Tcy (PR2 = 99 at 1:1, TMR2IE clear), four or five in each
// 430-Tcy window, keep no window from being parked, and the edges, the
// ISRs and the flags are those of the fiber run without fast-forward.
TEST(SpinParking, EventsWithoutAnInterruptKeepTheLoopParked) {
    Windowed parked = run_windowed("t0_toggle_ps256_t2", 430, 2'000'000);
    Windowed stepped = run_windowed("t0_toggle_ps256_t2", 430, 2'000'000, false);
    EXPECT_GT(parked.parked, 4 * parked.resumes); // 4 651 windows, 30 overflows
    EXPECT_EQ(stepped.parked, 0u);
    EXPECT_EQ(parked.tmr2_flags, stepped.tmr2_flags);
    EXPECT_GE(parked.tmr2_flags, 2'000'000u / 100 - 1);
    EXPECT_EQ(parked.edges, stepped.edges);
    EXPECT_EQ(parked.high.count, stepped.high.count);
    EXPECT_EQ(parked.high.worst_latency, kDatasheetLatencyTcy);
    EXPECT_EQ(parked.high.total_cycles, stepped.high.total_cycles);
    EXPECT_EQ(parked.now, stepped.now);
}

// A flag raised by the event at a window's very end is taken after the
// yield, at the next window's start: such a window is not parked.  Windows
// of 1 to 7 Tcy end at every cycle of the overflows (every 256 Tcy at 1:1);
// a skip, and so parking, needs two spin checks (2 Tcy apart) after the
// fiber resumes: windows of 5 and 7 Tcy have room for them, 1 to 3 do not.
TEST(SpinParking, ShortWindowsAndAFlagAtTheWindowsEnd) {
    Windowed stepped = run_windowed("t0_toggle", 128, 256 * 200, false);
    ASSERT_GE(stepped.high.count, 199u);
    for (uint64_t window : {1, 2, 3, 5, 7}) {
        Windowed r = run_windowed("t0_toggle", window, 256 * 200 / window * window);
        Windowed s = run_windowed("t0_toggle", window, 256 * 200 / window * window, false);
        EXPECT_EQ(r.parked > 0, window >= 5) << window;
        EXPECT_EQ(r.high.worst_latency, kDatasheetLatencyTcy) << window;
        EXPECT_EQ(r.high.count, s.high.count) << window;
        EXPECT_EQ(r.edges, s.edges) << window;
    }
}
