// A board under the scope: the slave rig with its units, their recorders,
// the bus's traffic and, on the commanding boards, the master stand-in's
// schedule.
#pragma once

#include "scope/options.h"
#include "scope/plot.h"
#include "boards/slave_rig.h"

#include <array>
#include <deque>
#include <memory>

namespace scope {

// A unit's move after calibration: positions (deg) over `ticks` periods.
struct Move {
    std::array<int, 3> position_deg;
    int ticks;
};

// The bus's traffic as the scope saw it.
struct BusFigures {
    uint64_t frames = 0;
    uint64_t bits = 0; // SOF to EOF plus intermission, stuff bits included
};

class Bench {
public:
    static constexpr uint64_t kAnalogPeriod = 100; // cycles between analog samples: 10 us at 40 MHz

    explicit Bench(const ScopeOptions &o);

    // Unit i's move: (30, -45, 20) deg over 25 ticks for the first unit,
    // the others' positions and durations stepped from it (decisions B21).
    static Move move_for(int unit);

    // Runs to `end` in the master's 20 ms periods; the analog recorders are
    // finished there.
    // Runs to `end`, or to the cycle a firmware faulted at; returns the
    // cycle reached.
    uint64_t run(uint64_t end);

    pic18::SlaveRig &rig() { return *rig_; }
    int units() const { return rig_->units(); }
    const pic18::EdgeRecorder &pwm(int unit, int i) const {
        return *pwm_.at(static_cast<std::size_t>(unit)).at(static_cast<std::size_t>(i));
    }
    std::vector<const pic18::EdgeRecorder *> digital() const;
    std::vector<const pic18::AnalogRecorder *> analog() const;
    // The traced signals in the order asked for.
    const std::vector<PlotTrace> &traces() const { return traces_; }
    bool commanding() const { return commanding_; }
    const BusFigures &bus_figures() const { return bus_; }

private:
    const pic18::EdgeRecorder &pin_recorder(int unit, const std::string &name, const std::string &label);
    pic18::AnalogNet &analog_net(int unit, const std::string &name);
    void command(uint64_t cycle);

    std::unique_ptr<pic18::SlaveRig> rig_;
    bool commanding_;
    std::deque<pic18::EdgeRecorder> pins_; // deque: recorders stay put as it grows
    std::deque<pic18::AnalogRecorder> nets_;
    std::vector<std::array<const pic18::EdgeRecorder *, 3>> pwm_;
    std::vector<PlotTrace> traces_;
    BusFigures bus_;
};

} // namespace scope
