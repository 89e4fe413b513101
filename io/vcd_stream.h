// The VCD of a run written as it goes: at each lock-step window boundary the
// recorders' changes before it go to the file in time order and the
// recorders may drop them, so memory stays at about one window's changes
// however long the run.
//
// Within a window the MCUs run one after the other, so the changes of
// different recorders arrive out of time order; once every MCU has reached
// the boundary, no change before it can still come.  The file is the one the
// whole recording would give: changes in time order, at one time the wires
// in recorder order, then the reals, each recorder's changes in the order
// they came (VcdWriter's rules: the last at one time wins).
#pragma once

#include "io/recorder.h"
#include "io/vcd.h"

#include <cstdint>
#include <limits>
#include <ostream>
#include <vector>

namespace pic18 {

class VcdStream {
public:
    static constexpr uint64_t kNoEnd = std::numeric_limits<uint64_t>::max();

    // Every recorder as a variable, wires first, time unit 1 Tcy (tcy_ps).
    // Only the window [begin_cycle, end_cycle] is written: the file starts at
    // begin_cycle with the values in force just before it (times stay the
    // run's cycles).  begin >= end: invalid_argument.
    VcdStream(std::ostream &out, uint64_t tcy_ps, std::vector<const EdgeRecorder *> wires,
              std::vector<const AnalogRecorder *> reals, uint64_t begin_cycle = 0, uint64_t end_cycle = kNoEnd);

    // Every change before `cycle` has been recorded (analog recorders
    // sampled up to it): write those not written yet.  The recorders may
    // then discard them.
    void write_before(uint64_t cycle);
    // The run ended at `end_cycle`: the changes up to it (and to the
    // window's end) and the final "#time".
    void finish(uint64_t end_cycle);

private:
    // One value change: a wire's edge (real false) or an analog sample.
    struct Change {
        uint64_t cycle;
        bool real;
        std::size_t var;
        std::size_t index;
    };

    void collect(uint64_t before);

    VcdWriter vcd_;
    std::vector<const EdgeRecorder *> wires_;
    std::vector<const AnalogRecorder *> reals_;
    std::vector<int> wire_ids_, real_ids_;
    uint64_t begin_, end_;
    uint64_t written_ = 0; // every change before it has been written
    std::vector<Change> batch_;
};

// The whole recording at once, as one stream finished at end_cycle.
void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               uint64_t end_cycle);
// The same with analog recorders as `real` variables after the wires.
void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               const std::vector<const AnalogRecorder *> &analog, uint64_t end_cycle);
// Only the window [begin_cycle, end_cycle].
void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               const std::vector<const AnalogRecorder *> &analog, uint64_t begin_cycle, uint64_t end_cycle);

} // namespace pic18
