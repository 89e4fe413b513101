// Records the edges of a pin with the cycle of each, for tests, the VCD
// writer and the pulse tables; and the voltage of an analog net over time.
#pragma once

#include "kernel/analog.h"
#include "kernel/pin.h"

#include <cstdint>
#include <iosfwd>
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
    bool initial() const { return initial_; }
    const std::vector<Edge> &edges() const { return edges_; }
    // Cycles between consecutive edges of one kind (rising->rising if rising).
    std::vector<uint64_t> intervals_between_edges() const;

private:
    std::string label_;
    bool initial_;
    std::vector<Edge> edges_;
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
    // Samples the drive in force up to `end_cycle`; call once the run is over.
    void finish(uint64_t end_cycle);
    const std::vector<AnalogSample> &samples() const { return samples_; }

private:
    void on_change(uint64_t cycle);
    void sample_wave(const AnalogNet::Drive &d, uint64_t end);
    void add(uint64_t cycle, double volts);

    AnalogNet &net_;
    std::string label_;
    uint64_t period_;
    uint64_t last_ = 0; // cycle of the last change seen
    std::vector<AnalogSample> samples_;
};

// One VCD file with every recorder as a 1-bit wire; time unit 1 Tcy.
void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               uint64_t end_cycle);
// The same with analog recorders as `real` variables after the wires.
void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               const std::vector<const AnalogRecorder *> &analog, uint64_t end_cycle);
// Only the window [begin_cycle, end_cycle]: the file starts at begin_cycle
// with the values in force just before it (times stay the run's cycles).
void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               const std::vector<const AnalogRecorder *> &analog, uint64_t begin_cycle, uint64_t end_cycle);

} // namespace pic18
