// Every command of the serial protocol (firmware/common/serial_protocol.h,
// docs/protocol.md) through the master firmware, byte for byte: the reply
// the PC receives and the CAN packets that crossed the bus for it.
#include "exchange.h"

using namespace pic18;
using namespace pic18::test;

namespace {

constexpr uint8_t kStartFlags = ACT0_PWM_ON | ACT0_FILTER_ON | NO_CONTROL;

std::array<uint8_t, 8> bytes(std::initializer_list<uint8_t> l) {
    std::array<uint8_t, 8> a{};
    std::copy(l.begin(), l.end(), a.begin());
    return a;
}

// The command's one request and its one answer; both must exist.
struct Traffic {
    can::Frame request, answer;
};

Traffic traffic(const MasterBench &b, const Exchange &x) {
    std::vector<BusFrame> req = actuations(b, x.command_end), ans = answers(b, x.command_end);
    EXPECT_EQ(req.size(), 1u);
    EXPECT_EQ(ans.size(), 1u);
    if (req.empty() || ans.empty())
        return {};
    EXPECT_EQ(ans[0].frame.data[7], req[0].frame.data[7]) << "the answer echoes the request's sequence number";
    return {req[0].frame, ans[0].frame};
}

} // namespace

TEST(MasterCommands, TestAnswersTheTestMessageWithoutCan) {
    MasterBench b;
    Exchange x = transact(b, {CMD_TEST, 0, 0, 0, 0, 0});
    EXPECT_EQ(x.reply, (Message{0xFA, 0xF9, 0xF8, 0xF7, 0xF6, 0xF5})) << hex(x.reply);
    EXPECT_TRUE(b.frames().empty());
}

// Positions: actuation packet 0 with the cached flags, positions and
// durations (start-up values: PWM and filter on, open loop, 0, 0), answered
// by sensor packet 0, whose state and positions the reply carries.
TEST(MasterCommands, ReadJointPositionsCarriesSensorPacket0) {
    MasterBench b;
    Exchange x = transact(b, {CMD_READJOINT, 0, JOINT_POSITION, 0, 0, 0});
    Traffic t = traffic(b, x);
    EXPECT_EQ(t.request.id, PROTO_ID(PROTO_KIND_ACT0, 0));
    EXPECT_EQ(t.request.data, bytes({kStartFlags, 0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(t.answer.id, PROTO_ID(PROTO_KIND_SENS0, 0));
    const auto &s = t.answer.data;
    EXPECT_EQ(x.reply,
              (Message{CMD_READJOINT, 0x00, s[SENS0_STATE], s[SENS0_POS(0)], s[SENS0_POS(1)], s[SENS0_POS(2)]}))
        << hex(x.reply);
}

// Currents, of the second unit: byte 1 is param << 4 | scu.
TEST(MasterCommands, ReadJointCurrentsOfAnotherUnit) {
    MasterBench b({.units = 2});
    Exchange x = transact(b, {CMD_READJOINT, 1, JOINT_CURRENT, 0, 0, 0});
    Traffic t = traffic(b, x);
    EXPECT_EQ(t.request.id, PROTO_ID(PROTO_KIND_ACT0, 1));
    EXPECT_EQ(t.answer.id, PROTO_ID(PROTO_KIND_SENS0, 1));
    const auto &s = t.answer.data;
    EXPECT_EQ(x.reply, (Message{CMD_READJOINT, 0x21, s[SENS0_STATE], s[SENS0_CURRENT(0)], s[SENS0_CURRENT(1)],
                                s[SENS0_CURRENT(2)]}))
        << hex(x.reply);
}

// Velocities come in sensor packet 1, asked for by PARAM_POLL; the state
// byte is the latest sensor packet 0's: 0 before the first, then its.
TEST(MasterCommands, ReadJointVelocitiesPollsSensorPacket1) {
    MasterBench b;
    Exchange x = transact(b, {CMD_READJOINT, 0, JOINT_VELOCITY, 0, 0, 0});
    Traffic t = traffic(b, x);
    EXPECT_EQ(t.request.id, PROTO_ID(PROTO_KIND_ACT1, 0));
    EXPECT_EQ(t.request.data, bytes({PARAM_POLL, 0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(t.answer.id, PROTO_ID(PROTO_KIND_SENS1, 0));
    const auto &v = t.answer.data;
    EXPECT_EQ(x.reply, (Message{CMD_READJOINT, 0x10, 0, v[SENS1_VEL(0)], v[SENS1_VEL(1)], v[SENS1_VEL(2)]}))
        << hex(x.reply);

    Exchange p = transact(b, {CMD_READJOINT, 0, JOINT_POSITION, 0, 0, 0});
    uint8_t state = traffic(b, p).answer.data[SENS0_STATE];
    ASSERT_NE(state, 0) << "PWM and filter flags at least";
    Exchange y = transact(b, {CMD_READJOINT, 0, JOINT_VELOCITY, 0, 0, 0});
    const auto &w = traffic(b, y).answer.data;
    EXPECT_EQ(y.reply, (Message{CMD_READJOINT, 0x10, state, w[SENS1_VEL(0)], w[SENS1_VEL(1)], w[SENS1_VEL(2)]}))
        << hex(y.reply);
}

TEST(MasterCommands, ReadSpecialCarriesTheForceSensors) {
    MasterBench b({.units = 4});
    Exchange x = transact(b, {CMD_READSPECIAL, 3, 0, 0, 0, 0});
    Traffic t = traffic(b, x);
    EXPECT_EQ(t.request.id, PROTO_ID(PROTO_KIND_ACT1, 3));
    EXPECT_EQ(t.request.data, bytes({PARAM_POLL, 0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(t.answer.id, PROTO_ID(PROTO_KIND_SENS1, 3));
    const auto &s = t.answer.data;
    EXPECT_EQ(x.reply, (Message{CMD_READSPECIAL, 3, s[SENS1_SPECIAL(0)], s[SENS1_SPECIAL(1)], s[SENS1_SPECIAL(2)],
                                s[SENS1_SPECIAL(3)]}))
        << hex(x.reply);
}

// Durations then positions (the PC's order: a duration alone starts no
// move, decisions K4); both stay in the cache, so a later read's actuation
// packet 0 carries them again.
TEST(MasterCommands, ApplyJointCachesDurationsAndPositions) {
    MasterBench b;
    Message ticks{CMD_APPLYJOINT, 0, APPLY_DURATION, 50, 0, 255};
    Exchange x = transact(b, ticks);
    EXPECT_EQ(x.reply, with_code(ticks, MESSAGE_SUCESS)) << hex(x.reply);
    EXPECT_EQ(traffic(b, x).request.data, bytes({kStartFlags, 0, 0, 0, 50, 0, 255, 0}));

    Message pos{CMD_APPLYJOINT, 0, APPLY_POSITION, 90, 0xA6 /* -90 */, 30};
    Exchange y = transact(b, pos);
    EXPECT_EQ(y.reply, with_code(pos, MESSAGE_SUCESS)) << hex(y.reply);
    EXPECT_EQ(traffic(b, y).request.data, bytes({kStartFlags, 90, 0xA6, 30, 50, 0, 255, 1}));

    Exchange z = transact(b, {CMD_READJOINT, 0, JOINT_POSITION, 0, 0, 0});
    EXPECT_EQ(traffic(b, z).request.data, bytes({kStartFlags, 90, 0xA6, 30, 50, 0, 255, 2}));
}

// The manual's gain order, 0 KI, 1 KP, 2 KD, onto protocol.h's parameters.
TEST(MasterCommands, ApplyControlGainsInTheManualsOrder) {
    MasterBench b;
    const std::array<uint8_t, 3> can_param{PARAM_KI, PARAM_KP, PARAM_KD};
    for (uint8_t param = CONTROL_KI; param <= CONTROL_KD; ++param) {
        Message m{CMD_APPLYCONTROL, 0, param, 8, 16, static_cast<uint8_t>(200 + param)};
        Exchange x = transact(b, m);
        EXPECT_EQ(x.reply, with_code(m, MESSAGE_SUCESS)) << hex(x.reply);
        Traffic t = traffic(b, x);
        EXPECT_EQ(t.request.id, PROTO_ID(PROTO_KIND_ACT1, 0));
        EXPECT_EQ(t.request.data, bytes({can_param[param], 8, 16, static_cast<uint8_t>(200 + param), 0, 0, 0, param}));
        EXPECT_EQ(t.answer.id, PROTO_ID(PROTO_KIND_SENS1, 0));
    }
}

// CONTROL_ON: the PID flags (actuation packet 1, PARAM_PIDON), then the
// control type in actuation packet 0's flags, each answered; then the
// success reply.  The type stays cached for later packets 0.
TEST(MasterCommands, ApplyControlOnSendsPidFlagsThenTheControlType) {
    MasterBench b;
    struct Case {
        std::array<uint8_t, 3> v, pid;
        uint8_t type;
    };
    uint8_t seq = 0;
    for (const Case &c : {Case{{1, 1, 0}, {1, 1, 0}, LOCOMOTION_CONTROL}, Case{{0, 3, 3}, {0, 1, 1}, BALANCE_CONTROL},
                          Case{{0, 0, 0}, {0, 0, 0}, NO_CONTROL}, Case{{2, 0, 0}, {1, 0, 0}, REACTION_CONTROL}}) {
        Message m{CMD_APPLYCONTROL, 0, CONTROL_ON, c.v[0], c.v[1], c.v[2]};
        Exchange x = transact(b, m);
        EXPECT_EQ(x.reply, with_code(m, MESSAGE_SUCESS)) << hex(x.reply);
        std::vector<BusFrame> req = actuations(b, x.command_end), ans = answers(b, x.command_end);
        ASSERT_EQ(req.size(), 2u);
        ASSERT_EQ(ans.size(), 2u);
        EXPECT_EQ(req[0].frame.id, PROTO_ID(PROTO_KIND_ACT1, 0));
        EXPECT_EQ(req[0].frame.data, bytes({PARAM_PIDON, c.pid[0], c.pid[1], c.pid[2], 0, 0, 0, seq++}));
        EXPECT_EQ(ans[0].frame.id, PROTO_ID(PROTO_KIND_SENS1, 0));
        EXPECT_EQ(req[1].frame.id, PROTO_ID(PROTO_KIND_ACT0, 0));
        EXPECT_EQ(req[1].frame.data,
                  bytes({static_cast<uint8_t>(ACT0_PWM_ON | ACT0_FILTER_ON | c.type), 0, 0, 0, 0, 0, 0, seq++}));
        EXPECT_EQ(ans[1].frame.id, PROTO_ID(PROTO_KIND_SENS0, 0));
        EXPECT_LT(ans[0].cycle, req[1].cycle) << "packet 0 after packet 1's answer";
    }
    Exchange z = transact(b, {CMD_READJOINT, 0, JOINT_POSITION, 0, 0, 0});
    EXPECT_EQ(traffic(b, z).request.data[ACT0_FLAGS], ACT0_PWM_ON | ACT0_FILTER_ON | REACTION_CONTROL);
}

// The edges of the valid ranges are accepted.
TEST(MasterCommands, RangeLimitsAreValid) {
    MasterBench b({.units = 8});
    for (const Message &m :
         {Message{CMD_APPLYJOINT, 7, APPLY_POSITION, 90, 0xA6 /* -90 */, 0},
          Message{CMD_APPLYCONTROL, 7, CONTROL_ON, 3, 3, 3}, Message{CMD_APPLYCONTROL, 7, CONTROL_KD, 255, 255, 255}}) {
        Exchange x = transact(b, m);
        EXPECT_EQ(x.reply, with_code(m, MESSAGE_SUCESS)) << hex(m);
    }
    EXPECT_EQ(transact(b, {CMD_READJOINT, 7, JOINT_CURRENT, 0, 0, 0}).reply[1], 0x27);
}

// MESSAGE_INVREQ: the command echoed, nothing sent on the bus.
TEST(MasterCommands, InvalidParametersGetInvreqAndNoCanTraffic) {
    MasterBench b({.units = 8});
    for (const Message &m : {
             Message{CMD_READJOINT, 8, JOINT_POSITION, 0, 0, 0},     // scu past 7
             Message{CMD_READJOINT, 0, 3, 0, 0, 0},                  // param past JOINT_CURRENT
             Message{CMD_READSPECIAL, 0x80, 0, 0, 0, 0},             // scu
             Message{CMD_APPLYJOINT, 255, APPLY_POSITION, 0, 0, 0},  // scu
             Message{CMD_APPLYJOINT, 0, 2, 0, 0, 0},                 // param past APPLY_DURATION
             Message{CMD_APPLYJOINT, 0, APPLY_POSITION, 0, 91, 0},   // +91 degrees
             Message{CMD_APPLYJOINT, 0, APPLY_POSITION, 0xA5, 0, 0}, // -91 degrees
             Message{CMD_APPLYJOINT, 0, APPLY_POSITION, 0, 0, 0x80}, // -128 degrees
             Message{CMD_APPLYCONTROL, 9, CONTROL_KP, 1, 1, 1},      // scu
             Message{CMD_APPLYCONTROL, 0, 4, 1, 1, 1},               // param past CONTROL_ON
             Message{CMD_APPLYCONTROL, 0, CONTROL_ON, 0, 4, 0},      // control type past 3
             Message{CMD_APPLYCONTROL, 0, CONTROL_ON, 1, 0, 2},      // two control types
         }) {
        uint64_t from = b.now();
        Exchange x = transact(b, m);
        EXPECT_EQ(x.reply, with_code(m, MESSAGE_INVREQ)) << hex(m);
        EXPECT_TRUE(actuations(b, from).empty()) << hex(m);
    }
    // Nothing was cached by the refused commands.
    Exchange z = transact(b, {CMD_READJOINT, 0, JOINT_POSITION, 0, 0, 0});
    EXPECT_EQ(traffic(b, z).request.data, bytes({kStartFlags, 0, 0, 0, 0, 0, 0, 0}));
}

// An unknown code: most likely a frame out of step, so a reception error.
TEST(MasterCommands, UnknownCodeGetsTheReceptionError) {
    MasterBench b;
    for (const Message &m :
         {Message{0x00, 1, 2, 3, 4, 5}, Message{0x07, 1, 2, 3, 4, 5}, Message{0xFB, 0, 0, 0, 0, 0}}) {
        Exchange x = transact(b, m);
        EXPECT_EQ(x.reply, with_code(m, MESSAGE_RXERROR)) << hex(m);
    }
    EXPECT_TRUE(b.frames().empty());
}

// MESSAGE_ERROR: the last reply again, byte for byte, whatever it was, and
// nothing on the bus; a second one gives the same again.
TEST(MasterCommands, MessageErrorRepeatsTheLastReplyExactly) {
    MasterBench b;
    const Message resend{MESSAGE_ERROR, 0, 0, 0, 0, 0};
    for (const Message &m : {Message{CMD_READJOINT, 0, JOINT_POSITION, 0, 0, 0}, Message{CMD_TEST, 0, 0, 0, 0, 0},
                             Message{CMD_APPLYJOINT, 9, 0, 0, 0, 0}, Message{CMD_READCANSTAT, 0, 0, 0, 0, 0}}) {
        Exchange first = transact(b, m);
        uint64_t from = b.now();
        EXPECT_EQ(transact(b, resend).reply, first.reply) << hex(m);
        EXPECT_EQ(transact(b, resend).reply, first.reply) << hex(m);
        EXPECT_TRUE(b.frames_with(PROTO_ID(PROTO_KIND_ACT0, 0), from).empty());
    }
}

// Healthy bus after one answered request: error-active, no counts, SCU 0
// alive, no COMSTAT bit seen.
TEST(MasterCommands, ReadCanStatOnAHealthyBus) {
    MasterBench b({.units = 2});
    transact(b, {CMD_READJOINT, 0, JOINT_POSITION, 0, 0, 0});
    Exchange x = transact(b, {CMD_READCANSTAT, 0, 0, 0, 0, 0});
    EXPECT_EQ(x.reply, (Message{CMD_READCANSTAT, CAN_STATE_ACTIVE, 0, 0, 0x01, 0x00})) << hex(x.reply);
    transact(b, {CMD_READSPECIAL, 1, 0, 0, 0, 0});
    EXPECT_EQ(transact(b, {CMD_READCANSTAT, 0, 0, 0, 0, 0}).reply[CANSTAT_ALIVE], 0x03);
}
