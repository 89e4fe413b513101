// One command and its reply on a MasterBench, and the CAN packets it
// caused, for the command, error and timing tests.
#pragma once

#include "master_bench.h"

#include <gtest/gtest.h>

#include <string>

namespace pic18::test {

// More than any command takes but one that ends in MESSAGE_CANERROR.
constexpr uint64_t kReplyWithin = 10 * kTcyPerMs;

struct Exchange {
    uint64_t command_end; // the command's last stop bit ends (RC7)
    Message reply;
    uint64_t reply_end; // the reply's last stop bit ends (RC6)
    uint64_t latency() const { return reply_end - command_end; }
};

// Sends `command` (from kStartCycle at the earliest) and runs until its
// reply is in; a missing reply fails the test.
inline Exchange transact(MasterBench &b, const Message &command, uint64_t within = kReplyWithin) {
    if (b.now() < kStartCycle)
        b.run_until(kStartCycle);
    std::size_t before = b.received().size();
    uint64_t end = b.send(command);
    if (!b.run_until_received(before + SERIAL_FRAME_BYTES, end + within)) {
        ADD_FAILURE() << "no reply within " << within << " Tcy";
        return {end, Message{}, end};
    }
    std::size_t k = before / SERIAL_FRAME_BYTES;
    return {end, b.reply(k), b.reply_end(k)};
}

inline Message with_code(Message m, uint8_t code) {
    m[MSG_CODE] = code;
    return m;
}

inline std::string hex(const Message &m) {
    std::string s;
    char buf[4];
    for (uint8_t v : m) {
        std::snprintf(buf, sizeof buf, "%02X ", v);
        s += buf;
    }
    return s;
}

// The frames the master sent for a command, and their answers: all
// actuation packets (identifiers 0x100..0x10F) and sensor packets
// (0x110..0x11F) delivered from `from` on.
inline std::vector<BusFrame> actuations(const MasterBench &b, uint64_t from) {
    std::vector<BusFrame> out;
    for (const BusFrame &f : b.frames())
        if (f.cycle >= from && PROTO_ID_VALID(f.frame.id) && PROTO_ID_KIND(f.frame.id) <= PROTO_KIND_ACT1)
            out.push_back(f);
    return out;
}

inline std::vector<BusFrame> answers(const MasterBench &b, uint64_t from) {
    std::vector<BusFrame> out;
    for (const BusFrame &f : b.frames())
        if (f.cycle >= from && PROTO_ID_VALID(f.frame.id) && PROTO_ID_KIND(f.frame.id) >= PROTO_KIND_SENS0)
            out.push_back(f);
    return out;
}

} // namespace pic18::test
