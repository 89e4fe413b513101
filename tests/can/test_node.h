// A scripted node for bus tests: sends its queue in order, records every
// callback as text ("t=113000 rx 123#...") and in typed lists.
#pragma once

#include "can/bus.h"
#include "can/candump.h"

#include <deque>
#include <string>
#include <vector>

namespace can_test {

using namespace can;

inline Frame frame(uint32_t id, std::vector<uint8_t> data, bool extended = false) {
    Frame f;
    f.id = id;
    f.extended = extended;
    f.dlc = static_cast<uint8_t>(data.size());
    std::copy(data.begin(), data.end(), f.data.begin());
    return f;
}

struct TestNode : Controller {
    std::deque<Frame> queue;
    std::vector<std::string> log;
    std::vector<std::pair<uint64_t, Frame>> received, transmitted;
    std::vector<uint64_t> lost;
    std::vector<std::pair<uint64_t, ErrorType>> errors;
    std::vector<std::pair<uint64_t, Counters>> states;

    std::optional<Frame> next_frame(uint64_t) override {
        if (queue.empty())
            return std::nullopt;
        return queue.front();
    }
    bool more_to_send() const override { return queue.size() > 1; }
    void on_arbitration_lost(uint64_t t) override {
        lost.push_back(t);
        note(t, "lost");
    }
    void on_error(uint64_t t, ErrorType e, bool tx) override {
        errors.emplace_back(t, e);
        note(t, std::string(tx ? "tx-" : "rx-") + name(e) + "-error");
    }
    void on_transmitted(uint64_t t, const Frame &f) override {
        transmitted.emplace_back(t, f);
        queue.pop_front();
        note(t, "tx " + candump_text(f));
    }
    void on_received(uint64_t t, const Frame &f) override {
        received.emplace_back(t, f);
        note(t, "rx " + candump_text(f));
    }
    void on_state(uint64_t t, const Counters &c) override {
        states.emplace_back(t, c);
        note(t, std::string(name(c.state)) + " tec=" + std::to_string(c.tec) + " rec=" + std::to_string(c.rec));
    }
    // Every node's notes in the order the bus made its callbacks, if set.
    std::vector<std::string> *all = nullptr;
    std::string tag;

    void note(uint64_t t, const std::string &s) {
        log.push_back("t=" + std::to_string(t) + " " + s);
        if (all)
            all->push_back(tag + " " + log.back());
    }
};

inline void send(Bus &bus, int node, TestNode &n, const Frame &f, uint64_t when) {
    n.queue.push_back(f);
    bus.frame_ready(node, when);
}

} // namespace can_test
