// The slave's CAN side (manual Fig. 9): each actuation packet in RXB0/RXB1
// answered with its sensor packet from the database, only this SCU's
// packets taken, the sequence number echoed.
#include "slave_support.h"

#include <gtest/gtest.h>

using namespace pic18;
using namespace pic18::test;

TEST(SlaveCan, AnswersOnlyItsOwnPacketsEachWithItsSensorPacket) {
    SlaveRigConfig c = rig_config("slave_nominal");
    c.scu_id = 5;
    c.leg = true;
    SlaveRig rig(c);
    MasterStandin &master = rig.master();
    master.actuate(0, 5, kOpenLoop, {0, 0, 0});    // seq 0
    master.actuate(0, 3, kOpenLoop, {10, 10, 10}); // seq 1, another SCU
    rig.run_for_ms(kCalibratedMs);
    rig.set_foot_forces(rig.now(), {10, 0, 0, 0});
    rig.run_for_ms(100);
    master.set_param(rig.now(), 5, PARAM_KP, {16, 16, 16}); // seq 2
    master.set_param(rig.now(), 4, PARAM_KP, {16, 16, 16}); // seq 3, another SCU
    master.actuate(rig.now(), 5, kOpenLoop, {0, 0, 0});     // seq 4
    rig.run_for_ms(5);

    ASSERT_EQ(master.sensor0().size(), 2u);
    ASSERT_EQ(master.sensor1().size(), 1u);
    EXPECT_EQ(master.unexpected_frames(), 0);
    const SensorPacket0 &first = master.sensor0()[0], &last = master.sensor0()[1];
    EXPECT_EQ(first.scu, 5);
    EXPECT_EQ(first.seq, 0);
    EXPECT_FALSE(first.state & STATE_CALIBRATED);
    EXPECT_EQ(last.seq, 4);
    EXPECT_EQ(last.state & (STATE_PWM | STATE_FILTER | STATE_CALIBRATED | STATE_DEADLINE_ERROR | STATE_CAN_ERROR),
              STATE_PWM | STATE_FILTER | STATE_CALIBRATED);
    const SensorPacket1 &s1 = master.sensor1()[0];
    EXPECT_EQ(s1.scu, 5);
    EXPECT_EQ(s1.seq, 2);
    // Calibrated unloaded: 128.  10 N on FL: 2.5 V, 8 bits 127, 7 bits 63, + 128.
    EXPECT_NEAR(s1.special[0], 191, 1);
    for (int k = 1; k < 4; ++k)
        EXPECT_EQ(s1.special[static_cast<std::size_t>(k)], 128) << "sensor " << k;
}

// checkCan (F16): replies nobody acknowledges drive the slave's transmit
// counter to error-passive; canError is set, reaches the master in the
// next sensor packet 0 once the bus is back, and clears after that.
TEST(SlaveCan, ErrorPassiveIsReportedOnceTheBusIsBack) {
    SlaveRig rig(rig_config("slave_nominal"));
    MasterStandin &master = rig.master();
    master.actuate(0, 0, kOpenLoop, {0, 0, 0});
    rig.run_for_ms(kCalibratedMs);
    int sent = master.sent_frames();
    master.actuate(rig.now(), 0, kOpenLoop, {0, 0, 0});
    while (master.sent_frames() == sent)
        rig.run_until(rig.now() + 10); // the request delivered, the reply not yet started
    uint64_t from_ns = rig.mcu().can().to_ns(rig.now());
    rig.bus().add_fault(can::parse_fault("noack:from=" + std::to_string(from_ns) +
                                         "ns:to=" + std::to_string(from_ns + 10'000'000) + "ns"));
    rig.run_for_ms(40);
    EXPECT_GE(rig.mcu().can().counters().tec, 120) << "16 ACK errors, then one success";
    const std::size_t replies = master.sensor0().size();
    EXPECT_FALSE(master.sensor0().back().state & STATE_CAN_ERROR) << "queued before the errors";
    master.actuate(rig.now(), 0, kOpenLoop, {0, 0, 0});
    rig.run_for_ms(40);
    master.actuate(rig.now(), 0, kOpenLoop, {0, 0, 0});
    rig.run_for_ms(40);
    ASSERT_EQ(master.sensor0().size(), replies + 2);
    EXPECT_TRUE(master.sensor0()[replies].state & STATE_CAN_ERROR);
    EXPECT_FALSE(master.sensor0()[replies + 1].state & STATE_CAN_ERROR);
}

namespace {

// The pulse widths of the three channels from `from` on.
std::array<std::vector<uint64_t>, 3> widths_from(const PwmRecorders &pwm, uint64_t from) {
    std::array<std::vector<uint64_t>, 3> w;
    for (int i = 0; i < 3; ++i)
        for (const Pulse &p : pulses_from(pwm[i], from))
            w[static_cast<std::size_t>(i)].push_back(p.width());
    return w;
}

} // namespace

// PARAM_POLL (protocol.h): an actuation packet 1 that sets nothing, answered
// with sensor packet 1.  A PID move polled every period with values 0 gives
// every pulse the move gives unpolled; taken for a gain or PARAM_PIDON, the
// 0s would stall the PID or switch it off.
TEST(SlaveCan, ParamPollSetsNothingAndIsAnsweredWithSensorPacket1) {
    std::array<std::array<std::vector<uint64_t>, 3>, 2> widths;
    for (bool poll : {false, true}) {
        SlaveRig rig(rig_config("slave_nominal"));
        PwmRecorders pwm(rig);
        MasterStandin &master = rig.master();
        master.actuate(0, 0, kOpenLoop, {0, 0, 0});
        rig.run_for_ms(kCalibratedMs);
        master.set_param(rig.now(), 0, PARAM_KP, {8, 8, 8});
        master.set_param(rig.now(), 0, PARAM_KI, {2, 2, 2});
        master.set_param(rig.now(), 0, PARAM_PIDON, {1, 1, 1});
        rig.run_for_ms(20);
        uint64_t from = rig.now();
        master.actuate(from, 0, kOpenLoop | LOCOMOTION_CONTROL, {40, -30, 20}, {25, 25, 25});
        std::size_t answers = master.sensor1().size();
        for (int period = 0; period < 40; ++period) {
            if (poll)
                master.set_param(rig.now(), 0, PARAM_POLL, {0, 0, 0});
            rig.run_for_ms(20);
        }
        widths[poll] = widths_from(pwm, from);
        if (!poll)
            continue;
        ASSERT_EQ(master.sensor1().size(), answers + 40);
        for (std::size_t k = answers; k < master.sensor1().size(); ++k)
            // Sequence numbers 0..4 went before the polls.
            EXPECT_EQ(master.sensor1()[k].seq, static_cast<uint8_t>(5 + k - answers)) << "echoes the poll's";
        EXPECT_EQ(master.unexpected_frames(), 0);
    }
    for (int i = 0; i < 3; ++i) {
        auto k = static_cast<std::size_t>(i);
        ASSERT_GE(widths[0][k].size(), 40u);
        EXPECT_EQ(widths[1][k], widths[0][k]) << "servo " << i;
        EXPECT_NE(widths[0][k].front(), widths[0][k].back()) << "servo " << i << " moved";
    }
}
