// The slave rig's wiring with small test firmwares: the SCU id jumpers on
// RA1..RA3, RC0..RC2 to servos 0..2, the multiplexer's selects and inputs
// in front of AN0, the CAN bus to the master stand-in; deterministic steps;
// bad configurations refused with a reason.
#include "boards/slave_rig.h"

#include "io/recorder.h"
#include "pic18/sfr_map.h"
#include "protocol.h"
#include "slave_pins.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace pic18;

namespace {

std::string fw(const std::string &name) { return std::string(FIRMWARE_DIR) + "/boards_" + name + ".so"; }

SlaveRigConfig wiring(int scu = 0) {
    SlaveRigConfig c;
    c.firmware = fw("rig_wiring");
    c.scu_id = scu;
    return c;
}

int id_on_rb4_to_rb6(SlaveRig &rig) {
    int id = 0;
    for (int bit = 0; bit < 3; ++bit)
        id |= rig.mcu().pin("RB" + std::to_string(4 + bit)).level() << bit;
    return id;
}

// A conversion: the channel selected, its input's voltage at GO (when the
// hold capacitor is disconnected) and the result's top byte.
struct Sample {
    int channel;
    double volts;
    int adresh;
};

std::vector<Sample> trace_conversions(SlaveRig &rig) {
    auto samples = std::make_shared<std::vector<Sample>>();
    auto channel = std::make_shared<int>(0);
    auto volts = std::make_shared<double>(0);
    Mcu &m = rig.mcu();
    m.bus().set_tracer([&rig, samples, channel, volts](const SfrAccess &a) {
        if (a.write && a.addr == sfr::LATC)
            *channel = (a.value & PIN_MUX_MASK) >> PIN_MUX_SHIFT;
        else if (a.write && a.addr == sfr::ADCON0 && (a.value & 0x04))
            *volts = rig.mux().channel(*channel).voltage(rig.mcu().now());
        else if (!a.write && a.addr == sfr::ADRESH)
            samples->push_back({*channel, *volts, a.value});
    });
    rig.run_for_ms(50);
    m.bus().set_tracer(nullptr);
    return *samples;
}

} // namespace

TEST(SlaveRig, JumpersCarryTheScuId) {
    for (int scu : {0, 5, 7, 2}) {
        SlaveRig rig(wiring(scu));
        rig.run_for_ms(0.1);
        EXPECT_EQ(id_on_rb4_to_rb6(rig), scu);
        EXPECT_EQ(rig.mcu().name(), "slave");
    }
}

// Pulses of 1.0, 1.5 and 2.0 ms (plus a few cycles of the firmware's
// writes) on RC0, RC1, RC2 command -90, 0 and +90 degrees on servos 0, 1, 2.
TEST(SlaveRig, PwmPinsDriveTheServosInOrder) {
    SlaveRig rig(wiring());
    rig.run_for_ms(300);
    EXPECT_NEAR(rig.servo(0).commanded_deg(), -90, 0.1);
    EXPECT_NEAR(rig.servo(1).commanded_deg(), 0, 0.1);
    EXPECT_NEAR(rig.servo(2).commanded_deg(), 90, 0.1);
    EXPECT_LT(rig.servo(0).angle_deg(rig.now()), -30);
    EXPECT_GT(rig.servo(2).angle_deg(rig.now()), 30);
}

// Y0..Y2 the servo lines, Y3..Y6 the foot sensors (1, 2, 3, 4 V from 4, 8,
// 12, 16 N), Y7 0 V: each conversion reads the selected input as it was at
// GO, to an 8-bit LSB (5 V / 256) either way.
TEST(SlaveRig, MultiplexerInputsReachAn0) {
    SlaveRigConfig c = wiring();
    c.initial_deg = {-40, 10, 60};
    SlaveRig rig(c);
    rig.set_foot_forces(0, {4, 8, 12, 16});
    std::vector<Sample> samples = trace_conversions(rig);
    ASSERT_EQ(samples.size(), 3u * 8u);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Sample &s = samples[i];
        ASSERT_EQ(s.channel, static_cast<int>(i % 8));
        EXPECT_NEAR(s.adresh, s.volts / 5 * 256, 1.0) << "conversion " << i;
    }
    for (int f = 0; f < 4; ++f)
        EXPECT_NEAR(samples[static_cast<std::size_t>(3 + f)].adresh, (f + 1) * 256 / 5.0, 1.0);
    EXPECT_EQ(samples[7].adresh, 0);
}

// The leg's load steps sit at whole milliseconds whatever the callers' run
// lengths, so runs cut differently end in the same state.
TEST(SlaveRig, RunsCutDifferentlyGiveTheSameMotion) {
    SlaveRigConfig c = wiring();
    c.initial_deg = {30, -45, 0};
    SlaveRig a(c), b(c);
    a.run_until(2'000'000);
    for (uint64_t t = 3'337; t < 2'000'000; t += 77'777)
        b.run_until(t);
    b.run_until(2'000'000);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(a.servo(i).angle_deg(a.now()), b.servo(i).angle_deg(b.now())) << i;
        EXPECT_EQ(a.servo(i).speed_deg_s(a.now()), b.servo(i).speed_deg_s(b.now())) << i;
    }
    EXPECT_NE(a.servo(0).angle_deg(a.now()), 30);
}

TEST(SlaveRig, MasterStandinTalksToTheSlaveOverCan) {
    SlaveRigConfig c;
    c.firmware = fw("can_answer");
    c.scu_id = 5;
    SlaveRig rig(c);
    MasterStandin &m = rig.master();
    m.actuate(10'000, 5, ACT0_PWM_ON | LOCOMOTION_CONTROL, {-10, 20, 30}, {1, 2, 3});
    m.actuate(10'000, 4, 0, {0, 0, 0}); // no SCU 4 on this bus
    m.set_param(10'000, 5, PARAM_KI, {7, 8, 9});
    rig.run_for_ms(5);
    EXPECT_EQ(m.sent_frames(), 3);
    ASSERT_EQ(m.sensor0().size(), 1u);
    const SensorPacket0 &s0 = m.sensor0()[0];
    EXPECT_EQ(s0.scu, 5);
    EXPECT_EQ(s0.state, ACT0_PWM_ON | LOCOMOTION_CONTROL);
    EXPECT_EQ(s0.position_deg, (std::array<int, 3>{-10, 20, 30}));
    EXPECT_EQ(s0.current, (std::array<int, 3>{1, 2, 3}));
    EXPECT_EQ(s0.seq, 0);
    EXPECT_GT(s0.cycle, 10'000u);
    ASSERT_EQ(m.sensor1().size(), 1u);
    EXPECT_EQ(m.sensor1()[0].velocity_deg_s, (std::array<int, 3>{PARAM_KI * 5, 7 * 5, 8 * 5}));
    EXPECT_EQ(m.sensor1()[0].special, (std::array<int, 4>{9, 0, 0, 0}));
    EXPECT_EQ(m.sensor1()[0].seq, 2);
    EXPECT_EQ(m.unexpected_frames(), 0);
}

namespace {

template <class E> std::string error_of(const SlaveRigConfig &c) {
    try {
        SlaveRig rig(c);
    } catch (const E &e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(SlaveRig, BadConfigurationsSayWhy) {
    SlaveRigConfig c = wiring();
    c.firmware = fw("nope");
    EXPECT_NE(error_of<FirmwareError>(c).find("boards_nope.so: cannot open"), std::string::npos);
    c = wiring(8);
    EXPECT_EQ(error_of<std::invalid_argument>(c), "slave rig: SCU id 8 is out of range 0..7");
    c = wiring(-1);
    EXPECT_EQ(error_of<std::invalid_argument>(c), "slave rig: SCU id -1 is out of range 0..7");
    c = wiring();
    c.servos[2] = "HS-999";
    EXPECT_NE(error_of<std::invalid_argument>(c).find("unknown servo preset 'HS-999'"), std::string::npos);
    c = wiring();
    c.presets_file = PLANT_DIR "/missing.conf";
    EXPECT_NE(error_of<std::runtime_error>(c).find("missing.conf: cannot open"), std::string::npos);
    c = wiring();
    c.firmware.clear();
    EXPECT_EQ(error_of<std::invalid_argument>(c), "slave rig: no firmware file given");
}

TEST(SlaveRig, WithoutTheLegFootForcesAreRefused) {
    SlaveRigConfig c = wiring();
    c.leg = false;
    SlaveRig rig(c);
    EXPECT_EQ(rig.leg(), nullptr);
    EXPECT_THROW(rig.set_foot_forces(0, {1, 1, 1, 1}), std::logic_error);
    rig.run_for_ms(25);
    EXPECT_NEAR(rig.servo(1).commanded_deg(), 0, 0.1);
}

namespace {

SlaveRigConfig units_of(const std::string &firmware, int units) {
    SlaveRigConfig c;
    c.firmware = firmware;
    c.units = units;
    return c;
}

// Cycles from each rising edge to the next.
std::vector<uint64_t> periods(const EdgeRecorder &r) {
    std::vector<uint64_t> out, rises;
    for (const Edge &e : r.edges())
        if (e.level)
            rises.push_back(e.cycle);
    for (std::size_t k = 1; k < rises.size(); ++k)
        out.push_back(rises[k] - rises[k - 1]);
    return out;
}

// Every unit's RC0..RC2 recorded from cycle 0.
std::vector<std::unique_ptr<EdgeRecorder>> record_pwm(SlaveRig &rig) {
    std::vector<std::unique_ptr<EdgeRecorder>> out;
    for (int u = 0; u < rig.units(); ++u)
        for (int i = 0; i < 3; ++i)
            out.push_back(std::make_unique<EdgeRecorder>(rig.unit(u).mcu().pin("RC" + std::to_string(i)), ""));
    return out;
}

} // namespace

// Three units on one bus, SCU ids 0..2 on their jumpers: each answers the
// packet addressed to it with its own identifier, none answers another's,
// and a packet for an absent unit goes unanswered.
TEST(SlaveRig, UnitsAnswerOnlyTheirOwnPackets) {
    SlaveRig rig(units_of(fw("can_answer"), 3));
    ASSERT_EQ(rig.units(), 3);
    MasterStandin &m = rig.master();
    for (int scu : {2, 0, 5, 1})
        m.actuate(10'000, scu, ACT0_PWM_ON, {10 * scu, -scu, scu}, {scu, scu, scu});
    rig.run_for_ms(5);
    EXPECT_EQ(m.sent_frames(), 4);
    ASSERT_EQ(m.sensor0().size(), 3u);
    for (int scu = 0; scu < 3; ++scu) {
        EXPECT_EQ(rig.unit(scu).scu_id(), scu);
        EXPECT_EQ(rig.unit(scu).mcu().name(), "slave" + std::to_string(scu));
        auto s = m.last_sensor0(scu);
        ASSERT_TRUE(s) << "unit " << scu;
        EXPECT_EQ(s->position_deg, (std::array<int, 3>{10 * scu, -scu, scu})) << "unit " << scu;
        EXPECT_EQ(s->current, (std::array<int, 3>{scu, scu, scu})) << "unit " << scu;
    }
    EXPECT_FALSE(m.last_sensor0(5));
    EXPECT_EQ(m.unexpected_frames(), 0);
    EXPECT_EQ(rig.system().mcus().size(), 3u);
}

// The slave firmware on three units, each told to drive its servos: every
// unit's three channels rise exactly every 200 000 Tcy (20 ms), and the
// units' servos each follow their own unit's pulses.
TEST(SlaveRig, EveryUnitsPwmPeriodIsExact) {
    SlaveRig rig(units_of(SLAVE_FIRMWARE, 3));
    auto rec = record_pwm(rig);
    for (int scu = 0; scu < 3; ++scu)
        rig.master().actuate(200'000, scu, ACT0_PWM_ON, {-60 + 60 * scu, 0, 0});
    rig.run_for_ms(400);
    for (std::size_t k = 0; k < rec.size(); ++k) {
        std::vector<uint64_t> p_all = periods(*rec[k]);
        ASSERT_GE(p_all.size(), 18u) << "unit " << k / 3 << " channel " << k % 3;
        for (uint64_t p : p_all)
            EXPECT_EQ(p, 200'000u) << "unit " << k / 3 << " channel " << k % 3;
    }
    for (int u = 0; u < 3; ++u)
        EXPECT_NEAR(rig.unit(u).servo(0).commanded_deg(), -60 + 60 * u, 1.0) << "unit " << u;
}

// Two rigs of three units built alike give the same edges on every unit
// and the same sensor packets at the same cycles.
TEST(SlaveRig, SeveralUnitsAreDeterministic) {
    auto run = [](std::vector<std::vector<Edge>> &edges, std::vector<uint64_t> &answers) {
        SlaveRig rig(units_of(SLAVE_FIRMWARE, 3));
        auto rec = record_pwm(rig);
        for (uint64_t t = 200'000; t < 3'000'000; t += 200'000)
            for (int scu = 0; scu < rig.units(); ++scu)
                rig.master().actuate(t, scu, ACT0_PWM_ON | LOCOMOTION_CONTROL, {10 * scu, -10, 5});
        rig.run_for_ms(300);
        for (const auto &r : rec)
            edges.push_back(r->edges());
        for (const SensorPacket0 &s : rig.master().sensor0())
            answers.push_back(s.cycle * 8 + static_cast<uint64_t>(s.scu));
    };
    std::vector<std::vector<Edge>> a, b;
    std::vector<uint64_t> sa, sb;
    run(a, sa);
    run(b, sb);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a[k].size(), b[k].size()) << k;
        for (std::size_t e = 0; e < a[k].size(); ++e)
            ASSERT_TRUE(a[k][e].cycle == b[k][e].cycle && a[k][e].level == b[k][e].level) << k << " edge " << e;
    }
    EXPECT_GE(sa.size(), 3u * 10u);
    EXPECT_EQ(sa, sb);
}

TEST(SlaveRig, UnitCountsOutsideTheBusAreRefused) {
    SlaveRigConfig c = wiring();
    c.units = 0;
    EXPECT_EQ(error_of<std::invalid_argument>(c), "slave rig: 0 units, wanted 1..8");
    c.units = 9;
    EXPECT_EQ(error_of<std::invalid_argument>(c), "slave rig: 9 units, wanted 1..8");
    c.units = 3;
    c.scu_id = 6;
    EXPECT_EQ(error_of<std::invalid_argument>(c), "slave rig: 3 units from SCU id 6 go past SCU id 7");
}

namespace {

struct BusRun {
    std::vector<std::string> frames; // "cycle id#data", as delivered
    std::vector<uint64_t> answers;   // the stand-in's sensor packets 0: cycle x 8 + SCU
    can::Bus::Stats stats;
};

// The board of `scope --board robot`: eight units of the slave firmware and
// the master stand-in, which sends every unit its packet (PWM on, home
// positions) every 20 ms from 20 ms on, as apps/scope/bench.cpp does.
// On more than one thread the units move between the threads every 5 ms,
// through every split, as the balance may move them (decisions J2).
BusRun robot_board(bool fast_path, double ms, unsigned threads = 1) {
    SlaveRigConfig config = units_of(SLAVE_FIRMWARE, 8);
    config.threads = threads;
    SlaveRig rig(config);
    rig.bus().set_fast_path(fast_path);
    BusRun r;
    rig.bus().on_frame(
        [&](uint64_t ns, const can::Frame &f) { r.frames.push_back(std::to_string(ns) + " " + can::candump_text(f)); });
    const uint64_t period = 20 * rig.cycles_per_ms(), end = static_cast<uint64_t>(ms * rig.cycles_per_ms());
    for (uint64_t t = period; t < end; t += period)
        for (int scu = 0; scu < 8; ++scu)
            rig.master().actuate(t, scu, ACT0_PWM_ON | LOCOMOTION_CONTROL, {0, 0, 0});
    const uint64_t step = 5 * rig.cycles_per_ms();
    for (std::size_t t = step, i = 0; t < end + step; t += step, ++i) {
        rig.run_until(std::min(t, end));
        if (threads == 2)
            rig.system().set_block_begins({0, 1 + i % 7, 8});
        else if (threads == 3)
            rig.system().set_block_begins({0, 1 + i % 5, 6 + i % 2, 8});
    }
    for (const SensorPacket0 &s : rig.master().sensor0())
        r.answers.push_back(s.cycle * 8 + static_cast<uint64_t>(s.scu));
    r.stats = rig.bus().stats();
    return r;
}

} // namespace

// The units' CAN modules sample at 70 % of the bit (firmware/common's
// BRGCON2), the stand-in at the bus's default 87.5 %, all on one cell
// grid: every frame is computed at once, and the same frames arrive at the
// same instants as bit by bit.  In 200 ms: 9 periods (20..180 ms) of 8
// packets, each unit answering its own with a sensor packet 0: 72 + 72
// frames.
// The robot board on two and three threads, its units moved between the
// threads every 5 ms: the same frames at the same instants as on one.
TEST(SlaveRig, RobotBoardOnThreadsWithMovingBlocksIsAsOnOne) {
    BusRun one = robot_board(true, 100);
    for (unsigned threads : {2u, 3u}) {
        BusRun more = robot_board(true, 100, threads);
        EXPECT_EQ(more.frames, one.frames) << threads << " threads";
        EXPECT_EQ(more.answers, one.answers) << threads << " threads";
    }
    EXPECT_GE(one.frames.size(), 4u * 16u);
}

TEST(SlaveRig, RobotBoardFramesAreAllAtOnceAndAsBitByBit) {
    BusRun fast = robot_board(true, 200), slow = robot_board(false, 200);
    EXPECT_EQ(fast.frames, slow.frames);
    EXPECT_EQ(fast.answers, slow.answers);
    EXPECT_EQ(fast.stats.frames, fast.frames.size());
    EXPECT_EQ(fast.stats.frames_at_once, fast.stats.frames);
    EXPECT_EQ(slow.stats.frames_at_once, 0u);
    EXPECT_EQ(fast.answers.size(), 72u);
    EXPECT_EQ(fast.stats.frames, 144u);
}
