// Records the edges of a pin with the cycle of each, for tests, the VCD
// stream and the pulse tables; and the voltage of an analog net over time.
//
// A recorder keeps what it recorded until discard_before() drops it.  A long
// run hands the changes to its consumers (vcd_stream.h, the scope's table and
// picture) at each lock-step window boundary, once every MCU has reached it,
// and then discards them, so a recorder holds about one window's changes
// however long the run.  A recorder nobody discards keeps everything (tests).
#pragma once

#include "kernel/analog.h"
#include "kernel/pin.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pic18 {

struct Edge {
    uint64_t cycle;
    bool level;
};

class EdgeRecorder {
public:
    EdgeRecorder(Pin &pin, std::string label);
    const std::string &label() const { return label_; }
    // The pin's level when recording began.
    bool initial() const { return initial_; }
    // The edges since the last discard_before(), in the order they came.
    const std::vector<Edge> &edges() const { return edges_; }
    // Cycles between consecutive edges of one kind (rising->rising if rising).
    std::vector<uint64_t> intervals_between_edges() const;
    // Drops the edges before `cycle`: its consumers have had them.  An edge
    // recorded before an earlier cut (out of time order, which the lock-step
    // windows rule out) is a logic_error here.
    void discard_before(uint64_t cycle);

private:
    void on_edge(uint64_t cycle, bool level);

    std::string label_;
    bool initial_;
    std::vector<Edge> edges_;
    uint64_t cut_ = 0;
    std::optional<uint64_t> late_; // the first edge recorded before cut_
};

struct AnalogSample {
    uint64_t cycle;
    double volts;
};

// Samples an analog net from cycle 0: at each change of its drive, and every
// `period` cycles (multiples of it) while the drive is a function of the
// cycle.  The samples before a change come from the drive that was in force
// (AnalogNet::previous), so they are exact whenever the run is cut.  A value
// equal to the last one is not kept; an open net keeps its last value (a
// capacitor on it holds its charge).
class AnalogRecorder {
public:
    AnalogRecorder(AnalogNet &net, std::string label, uint64_t period);
    const std::string &label() const { return label_; }
    // Takes the grid samples before `cycle` of the drive in force now; call
    // at a boundary every MCU has reached, before the consumers read.
    void sample_before(uint64_t cycle);
    // Samples the drive in force up to `end_cycle`; call once the run is over.
    void finish(uint64_t end_cycle) { sample_before(end_cycle + 1); }
    // The samples since the last discard_before(), the first of them the
    // value held from before (at cycle 0 the net's first value).
    const std::vector<AnalogSample> &samples() const { return samples_; }
    // Drops the samples before `cycle` but the last of them, the value held
    // at `cycle`; a sample recorded before an earlier cut is a logic_error.
    void discard_before(uint64_t cycle);

private:
    void on_change(uint64_t cycle);
    void sample_wave(const AnalogNet::Drive &d, uint64_t end);
    void add(uint64_t cycle, double volts);

    AnalogNet &net_;
    std::string label_;
    uint64_t period_;
    uint64_t last_ = 0; // the grid is sampled up to here (a change's cycle, or a boundary's)
    std::vector<AnalogSample> samples_;
    uint64_t cut_ = 0;
    std::optional<uint64_t> late_; // the first sample taken before cut_
};

} // namespace pic18
