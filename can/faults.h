// Fault injection on the bus, and the textual SPEC of the runner's
// `--can-fault SPEC` option (grammar in docs/can-bus.md).  Every fault is
// deterministic: a random one takes its seed.
#pragma once

#include "can/frame.h"

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

namespace can {

inline constexpr uint64_t kForever = UINT64_MAX;
inline constexpr int kAllNodes = -1;

// One sample inverted: the sample a node (or every node) takes in
// [at, at + one bus bit time).
struct BitFlipAt {
    uint64_t at;
    int node = kAllNodes;
};

// Each sample inverted with probability p, drawn per bus bit time.
struct BitFlipRate {
    uint64_t threshold; // p scaled to 2^64
    uint64_t seed;
    int node = kAllNodes;
    uint64_t from = 0, to = kForever;
};

struct Disconnect {
    int node;
    uint64_t from, to = kForever;
};

struct NoAck {
    uint64_t from = 0, to = kForever;
};

// The node is taken over and sends `frame` back to back.
struct Babble {
    int node;
    Frame frame;
    uint64_t from = 0, to = kForever;
};

struct StuckDominant {
    uint64_t from, to;
};

using Fault = std::variant<BitFlipAt, BitFlipRate, Disconnect, NoAck, Babble, StuckDominant>;

struct FaultSpecError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Parses one SPEC; throws FaultSpecError with a one-line message.
Fault parse_fault(const std::string &spec);

// "1.5ms" -> 1500000; units ns, us, ms, s.  nullopt if malformed.
std::optional<uint64_t> parse_duration_ns(const std::string &text);

} // namespace can
