// The slave on a faulty CAN bus (docs/slave-firmware.md, "CAN faults",
// F18-F21): what the slave's module and the master see, in simulated
// cycles, and that the actuation side never depends on CAN.
#include "slave_support.h"

#include "pic18/sfr_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <set>
#include <vector>

using namespace pic18;
using namespace pic18::test;

namespace {

constexpr int kSlave = 0;        // node numbers on the rig's bus (B8)
constexpr uint64_t kBitTcy = 10; // 1 Mbit/s at 40 MHz
constexpr uint64_t kRecoveryTcy = 128 * 11 * kBitTcy;
constexpr uint64_t kNoiseTcy = 12000; // 1.2 ms: past bus-off, ends before recovery
const std::array<int, 3> kPose{30, -45, 20};
// The master's polls: this far before a rise, so that the slave's answer
// and what a fault does to it fall before the main loop's checkCan.
constexpr uint64_t kPollLeadTcy = 15000;

std::string ns_spec(SlaveRig &rig, uint64_t cycle) { return std::to_string(rig.mcu().can().to_ns(cycle)) + "ns"; }

// The first cycle (to one bus bit) at which the slave's module was in each
// error state, watched while the rig runs.
struct StateWatch {
    uint64_t passive = 0, bus_off = 0, active_again = 0;
    void see(uint64_t cycle, const can::Counters &c) {
        if (c.state == can::ErrorState::Passive && !passive)
            passive = cycle;
        if (c.state == can::ErrorState::BusOff && !bus_off)
            bus_off = cycle;
        if (c.state == can::ErrorState::Active && bus_off && !active_again)
            active_again = cycle;
    }
};

// A calibrated slave at kPose, the master polling once a period; the last
// rise of servo 0's PWM is the periods' origin.
struct FaultBench {
    SlaveRig rig{rig_config("slave_nominal")};
    PwmRecorders pwm{rig};
    EdgeRecorder busy{rig.mcu().pin("RB" + std::to_string(PIN_BUSY_BIT)), "busy"};
    uint64_t origin = 0;
    int polls = 0;
    std::set<int> skipped; // polls the master leaves out

    FaultBench() {
        rig.master().actuate(0, 0, kOpenLoop, {0, 0, 0});
        rig.run_for_ms(kCalibratedMs);
        rig.master().actuate(rig.now(), 0, kOpenLoop, kPose);
        rig.run_for_ms(100);
        origin = pulses(pwm[0]).back().rise;
    }
    uint64_t poll_cycle(int k) const { return origin + static_cast<uint64_t>(k) * kPeriodTcy - kPollLeadTcy; }
    // Polls k = polls.. up to `until`, stepping one bus bit and calling `watch`.
    void run_polling(
        uint64_t until, const std::function<void()> &watch = [] {}) {
        while (rig.now() < until) {
            if (rig.now() >= poll_cycle(polls + 1)) {
                if (!skipped.count(polls + 1))
                    rig.master().actuate(rig.now(), 0, kOpenLoop, kPose);
                ++polls;
            }
            rig.run_until(rig.now() + kBitTcy);
            watch();
        }
    }
    // The poll k's actuation packet delivered: the cycle just after.
    uint64_t run_to_delivery(int k) {
        run_polling(poll_cycle(k) + kBitTcy);
        int sent = rig.master().sent_frames();
        while (rig.master().sent_frames() == sent)
            rig.run_until(rig.now() + kBitTcy);
        return rig.now();
    }
    // Sequence numbers: 0 the start, 1 the pose, then poll k's is k + 1 (B10).
    const SensorPacket0 *answer(int k) {
        for (const SensorPacket0 &s : rig.master().sensor0())
            if (s.seq == k + 1 && s.cycle > origin)
                return &s;
        return nullptr;
    }
};

// Every rise of every channel from two periods before `from` exactly one
// period after the last, every width kPose's (F4: 9 960 + 56 x (angle + 90)).
void expect_pwm_untouched(FaultBench &b, uint64_t from, uint64_t to) {
    for (int i = 0; i < 3; ++i) {
        std::vector<Pulse> p = pulses_from(b.pwm[i], from - 2 * kPeriodTcy);
        const uint64_t width = 9960 + 56 * static_cast<uint64_t>(kPose[static_cast<std::size_t>(i)] + 90);
        ASSERT_GT(p.size(), (to - from) / kPeriodTcy) << "channel " << i;
        EXPECT_EQ(p[0].width(), width) << "channel " << i;
        for (std::size_t k = 1; k < p.size(); ++k) {
            EXPECT_EQ(p[k].rise - p[k - 1].rise, kPeriodTcy) << "channel " << i << " pulse " << k;
            EXPECT_EQ(p[k].width(), width) << "channel " << i << " pulse " << k;
        }
    }
}

// After a fault the slave's module never counted (babble, disconnection):
// the first answer within 1 ms of its end, no answer with STATE_CAN_ERROR,
// PWM untouched throughout.
void expect_silent_fault_passed(FaultBench &b, const SensorPacket0 &first, uint64_t start, uint64_t end) {
    EXPECT_GT(first.cycle, end);
    EXPECT_LT(first.cycle, end + kTcyPerMs);
    for (int k = 3; k <= b.polls; ++k) {
        if (const SensorPacket0 *s = b.answer(k)) {
            EXPECT_FALSE(s->state & STATE_CAN_ERROR) << "poll " << k;
        }
    }
    expect_pwm_untouched(b, start, b.rig.now());
}

} // namespace

// Noise on the slave's transceiver (its samples flipped, p = 0.1 a bit,
// seeded) while it answers poll 5: every attempt fails with a bit error,
// TEC climbs 8 an attempt through error-passive to bus-off; the noise ends
// while the module is off the bus.  The module is back after exactly 128 x
// 11 recessive bits from the bus's last dominant bit, checkCan had aborted
// the stale answer meanwhile, the next answer carries STATE_CAN_ERROR, the
// one after that no longer; PWM never notices.
TEST(SlaveCanFaults, NoisyTransceiverGoesBusOffAndRecoversAfter128x11Bits) {
    FaultBench b;
    uint64_t start = b.run_to_delivery(5);
    b.rig.bus().add_fault(can::parse_fault("bitflip:p=0.1:seed=7:node=0:from=" + ns_spec(b.rig, start) +
                                           ":to=" + ns_spec(b.rig, start + kNoiseTcy)));
    StateWatch w;
    std::optional<uint8_t> txb0con; // at the recovery: what checkCan's ABAT left
    // The errors the master (receiving only) counts while the slave is off
    // the bus: each is the start of its 6-bit active error flag.
    const int master = b.rig.master().node();
    int master_rec = b.rig.bus().counters(master).rec;
    std::vector<uint64_t> master_errors;
    b.run_polling(b.poll_cycle(9), [&] {
        w.see(b.rig.now(), b.rig.bus().counters(kSlave));
        if (w.active_again && !txb0con)
            txb0con = b.rig.mcu().bus().read(sfr::TXB0CON);
        int rec = b.rig.bus().counters(master).rec;
        if (rec > master_rec && w.bus_off && !w.active_again)
            master_errors.push_back(b.rig.now());
        master_rec = rec;
    });

    ASSERT_GT(w.passive, start);
    ASSERT_GT(w.bus_off, w.passive);
    ASSERT_GT(w.active_again, w.bus_off);
    EXPECT_LT(w.bus_off, start + kNoiseTcy) << "off the bus before the noise ends";
    // checkCan (the end of the main loop's pass, RB0 falling) ran in bus-off.
    std::vector<Pulse> passes = pulses_from(b.busy, w.bus_off - kPeriodTcy);
    EXPECT_TRUE(std::any_of(passes.begin(), passes.end(),
                            [&](const Pulse &p) { return p.fall > w.bus_off && p.fall < w.active_again; }));

    ASSERT_TRUE(txb0con);
    EXPECT_EQ(*txb0con & (1u << bits::TXB0CON::TXABT | 1u << bits::TXB0CON::TXREQ), 1u << bits::TXB0CON::TXABT);
    ASSERT_NE(b.answer(4), nullptr);
    EXPECT_EQ(b.answer(5), nullptr) << "aborted in bus-off, never sent";
    const SensorPacket0 *next = b.answer(6), *later = b.answer(7);
    ASSERT_NE(next, nullptr);
    ASSERT_NE(later, nullptr);
    EXPECT_GT(next->cycle, b.poll_cycle(6));
    EXPECT_TRUE(next->state & STATE_CAN_ERROR);
    EXPECT_FALSE(later->state & STATE_CAN_ERROR);
    EXPECT_EQ(b.rig.master().unexpected_frames(), 0);
    expect_pwm_untouched(b, start, b.rig.now());
    // Recovery (rule 12, decisions C10): 128 runs of 11 recessive bits, a
    // dominant bit restarting the current run, so the module is back
    // exactly 128 x 11 bit times after the bus's last dominant bit: the
    // bus-off bit, or, when the slave went bus-off inside its own frame,
    // the end of the master's active error flag (6 dominant bits) for that
    // frame, which the master finds broken by a stuff error at most 6
    // recessive bits later (no run completes before it).  Then the bus is
    // idle: the next poll is a period later.
    ASSERT_LE(master_errors.size(), 1u) << "at most the master's flag, then an idle bus";
    uint64_t last_dominant = w.bus_off;
    if (!master_errors.empty()) {
        EXPECT_LE(master_errors[0] - w.bus_off, 6 * kBitTcy) << "the stuff rule";
        last_dominant = master_errors[0] + 6 * kBitTcy;
    }
    EXPECT_EQ(w.active_again - last_dominant, kRecoveryTcy) << "1408 recessive bits after the last dominant one";
    // The figures of docs/slave-firmware.md, "CAN faults" (seed 7).
    // Regression snapshots: where the seeded flips land in the answer's
    // bits, which moves with the cycle the slave's lowISR queues it.
    EXPECT_EQ(w.passive - start, 3110u);
    EXPECT_EQ(w.bus_off - start, 7650u);
    EXPECT_TRUE(master_errors.empty()) << "seed 7: bus-off with the bus otherwise idle";
    // Derived from that: the bus-off bit is the last dominant one.
    EXPECT_EQ(w.active_again - w.bus_off, kRecoveryTcy); // 14 080
}

// Two bursts: the first leaves the slave error-passive (checkCan sets
// canError) and its answer then goes; poll 6's answer is built with
// STATE_CAN_ERROR, and the second burst takes the module bus-off before it
// leaves, so checkCan aborts it.  The bit counts as reported only once a
// packet carrying it has gone out (F21), so poll 7's answer carries it.
TEST(SlaveCanFaults, BusOffAfterErrorPassiveIsStillReported) {
    FaultBench b;
    uint64_t first = b.run_to_delivery(5);
    constexpr uint64_t kToPassiveTcy = 4000; // seed 7: error-passive at 3 110, bus-off would be at 7 650
    b.rig.bus().add_fault(can::parse_fault("bitflip:p=0.1:seed=7:node=0:from=" + ns_spec(b.rig, first) +
                                           ":to=" + ns_spec(b.rig, first + kToPassiveTcy)));
    uint64_t second = b.run_to_delivery(6);
    b.rig.bus().add_fault(can::parse_fault("bitflip:p=0.1:seed=8:node=0:from=" + ns_spec(b.rig, second) +
                                           ":to=" + ns_spec(b.rig, second + kNoiseTcy)));
    StateWatch w;
    b.run_polling(b.poll_cycle(10), [&] { w.see(b.rig.now(), b.rig.bus().counters(kSlave)); });

    ASSERT_GT(w.passive, first);
    ASSERT_GT(w.bus_off, second);
    std::vector<Pulse> passes = pulses_from(b.busy, w.bus_off - kPeriodTcy);
    EXPECT_TRUE(std::any_of(passes.begin(), passes.end(), [&](const Pulse &p) {
        return p.fall > w.bus_off && p.fall < w.active_again;
    })) << "checkCan ran in bus-off";
    const SensorPacket0 *passive = b.answer(5), *next = b.answer(7), *later = b.answer(8);
    ASSERT_NE(passive, nullptr);
    EXPECT_FALSE(passive->state & STATE_CAN_ERROR) << "built before the errors";
    EXPECT_EQ(b.answer(6), nullptr) << "aborted in bus-off";
    ASSERT_NE(next, nullptr);
    ASSERT_NE(later, nullptr);
    EXPECT_TRUE(next->state & STATE_CAN_ERROR);
    EXPECT_FALSE(later->state & STATE_CAN_ERROR);
}

// F21 with a master that skips the poll after the abort: checkCan runs on a
// healthy bus in the period without an answer, and keeps canError, since no
// packet carrying it has gone out; poll 8's answer carries it.
TEST(SlaveCanFaults, CanErrorWaitsForAnAnswerThatGoesOut) {
    FaultBench b;
    uint64_t first = b.run_to_delivery(5);
    b.rig.bus().add_fault(can::parse_fault("bitflip:p=0.1:seed=7:node=0:from=" + ns_spec(b.rig, first) +
                                           ":to=" + ns_spec(b.rig, first + 4000)));
    uint64_t second = b.run_to_delivery(6);
    b.rig.bus().add_fault(can::parse_fault("bitflip:p=0.1:seed=8:node=0:from=" + ns_spec(b.rig, second) +
                                           ":to=" + ns_spec(b.rig, second + kNoiseTcy)));
    b.skipped = {7};
    b.run_polling(b.poll_cycle(11));

    EXPECT_EQ(b.answer(6), nullptr) << "aborted in bus-off";
    // The skipped poll takes no sequence number: poll 8 answers as 7.
    const SensorPacket0 *next = b.answer(7), *later = b.answer(8);
    ASSERT_NE(next, nullptr);
    ASSERT_NE(later, nullptr);
    EXPECT_GT(next->cycle, b.poll_cycle(8));
    EXPECT_TRUE(next->state & STATE_CAN_ERROR);
    EXPECT_FALSE(later->state & STATE_CAN_ERROR);
}

namespace {

// A third node that never has anything to send: the babble fault takes it
// over (a broken unit's controller sending one frame back to back).
struct QuietNode : can::Controller {
    std::optional<can::Frame> next_frame(uint64_t) override { return std::nullopt; }
};

} // namespace

// A node babbling identifier 0 for 100 ms: it wins every arbitration, so
// the master's polls wait and no sensor packet comes; every frame is
// acknowledged and no error counter moves, so checkCan sees nothing and the
// answers after it carry no STATE_CAN_ERROR.  The master's backlog then
// goes out back to back, one poll about every 1 220 Tcy, and its
// identifiers win over the answers, so no answer goes before the last
// poll: lowISR (about 1 050 Tcy) takes in each poll before the next one
// arrives (no RXB0 overflow), the first three answers fill the three TX
// buffers, and the fourth and fifth polls find them full: their answers
// are dropped.
TEST(SlaveCanFaults, BabblingNodeSilencesTheSlaveWithoutAnyErrorCounted) {
    FaultBench b;
    QuietNode quiet;
    int babbler = b.rig.bus().attach(quiet);
    uint64_t start = b.origin + 2 * kPeriodTcy, end = start + 100 * kTcyPerMs;
    b.rig.bus().add_fault(can::parse_fault("babble:node=" + std::to_string(babbler) +
                                           ":id=0:data=0011223344556677:from=" + ns_spec(b.rig, start) +
                                           ":to=" + ns_spec(b.rig, end)));
    // Any counter going up is an error counted (the master's TEC comes down
    // from its start, before the slave's module was on the bus).
    std::array<can::Counters, 2> last{b.rig.bus().counters(kSlave), b.rig.bus().counters(b.rig.master().node())};
    bool counted = false;
    b.run_polling(end + 3 * kPeriodTcy, [&] {
        for (int node : {kSlave, b.rig.master().node()}) {
            const can::Counters &c = b.rig.bus().counters(node);
            can::Counters &l = last[static_cast<std::size_t>(node)];
            counted = counted || c.tec > l.tec || c.rec > l.rec;
            l = c;
        }
    });

    EXPECT_FALSE(counted) << "no error counted anywhere";
    MasterStandin &m = b.rig.master();
    std::vector<SensorPacket0> during, after;
    for (const SensorPacket0 &s : m.sensor0())
        (s.cycle > start && s.cycle < end ? during : after).push_back(s);
    EXPECT_TRUE(during.empty());
    // Polls 3..7 were queued during the babble: 5 back to back at its end.
    int answered = 0;
    for (int k = 3; k <= 7; ++k)
        answered += b.answer(k) != nullptr;
    EXPECT_EQ(answered, 3);
    EXPECT_EQ(b.answer(6), nullptr) << "the three TX buffers full";
    EXPECT_EQ(b.answer(7), nullptr) << "the three TX buffers still full";
    EXPECT_FALSE(b.rig.mcu().bus().read(sfr::COMSTAT) & (1u << bits::COMSTAT::RXB0OVFL))
        << "every poll taken in: the answers were dropped, not the polls";
    const SensorPacket0 *first = b.answer(3);
    ASSERT_NE(first, nullptr);
    expect_silent_fault_passed(b, *first, start, end);
    // The figures of docs/slave-firmware.md, "CAN faults".  The babble
    // frame, 0x000 with 00 11 22 33 44 55 66 77, is 108 bits and 6 stuff
    // bits, 117 bit times with the intermission; the bus is idle at the
    // start (the last poll and its answer were 1.5 ms before), so the
    // babbler is asked within a bit of it and then every 117 bits, while
    // inside the 100 000 bit times of its span: k = 0..854, 855 frames.
    EXPECT_EQ(m.unexpected_frames(), 855);
    // Regression snapshot: the first answer ends after the babble's last
    // frame, the five polls and its own frame, all bus time (lowISR queues
    // each answer before the next poll ends).
    EXPECT_EQ(first->cycle - end, 7599u);
}

// The slave's bus wires cut for 100 ms: the master's polls get no ACK, it
// climbs to error-passive and retries back to back; the slave sees nothing
// and counts nothing, so it never reports STATE_CAN_ERROR.  Reconnected, it
// waits 11 recessive bits, the retried poll goes through, and the backlog
// is answered in full: the error-passive master waits 8 more bits after
// each frame (suspend transmission), so the answers go in between.
TEST(SlaveCanFaults, DisconnectedSlaveLeavesTheMasterErrorPassive) {
    FaultBench b;
    uint64_t start = b.origin + 2 * kPeriodTcy, end = start + 100 * kTcyPerMs;
    b.rig.bus().add_fault(
        can::parse_fault("disconnect:node=0:from=" + ns_spec(b.rig, start) + ":to=" + ns_spec(b.rig, end)));
    MasterStandin &m = b.rig.master();
    int worst_master_tec = 0, tec_at_start = -1;
    bool slave_counted = false;
    b.run_polling(end + 3 * kPeriodTcy, [&] {
        if (tec_at_start < 0 && b.rig.now() >= start)
            tec_at_start = b.rig.bus().counters(m.node()).tec;
        worst_master_tec = std::max(worst_master_tec, b.rig.bus().counters(m.node()).tec);
        slave_counted = slave_counted || b.rig.bus().counters(kSlave) != can::Counters{};
    });

    EXPECT_FALSE(slave_counted);
    EXPECT_GE(worst_master_tec, 128) << "error-passive";
    EXPECT_LT(worst_master_tec, 256) << "ACK errors of a passive transmitter do not count";
    for (const SensorPacket0 &s : m.sensor0())
        EXPECT_FALSE(s.cycle > start && s.cycle < end) << "an answer while disconnected";
    const SensorPacket0 *first = b.answer(3);
    ASSERT_NE(first, nullptr);
    expect_silent_fault_passed(b, *first, start, end);
    int answered = 0;
    for (int k = 3; k <= 7; ++k)
        answered += b.answer(k) != nullptr;
    // The figures of docs/slave-firmware.md, "CAN faults".
    EXPECT_EQ(answered, 5) << "the passive master's suspend field lets the answers in between";
    // Rule 3: 8 for each unacknowledged poll while error-active; from 128 on
    // its passive flag meets no dominant bit (the slave is gone), so ACK
    // errors count no more (exception 1): the first of TEC + 8 k at or above
    // 128.  The TEC at the fault's start is what the master's start-up
    // (alone on the bus before the slave's module joined) left, less one
    // per success since: 12 here (measured, not derived), so 12 + 15 x 8.
    EXPECT_EQ(worst_master_tec, tec_at_start + 8 * ((128 - tec_at_start + 7) / 8)) << "from " << tec_at_start;
    EXPECT_EQ(worst_master_tec, 132);
    // Regression snapshot: the retried poll 3, then poll 4 (lowISR queues
    // poll 3's answer about 1 010 Tcy after its delivery, while poll 4 is on
    // the bus), then the answer in the suspend field after poll 4.
    EXPECT_EQ(first->cycle - end, 4069u);
}
