// A board under the scope: the slave rig, its recorders and, on the
// `slave` board, the master stand-in's schedule.
#pragma once

#include "options.h"
#include "plot.h"
#include "slave_rig.h"

#include <array>
#include <deque>
#include <memory>

namespace scope {

class Bench {
public:
    static constexpr uint64_t kAnalogPeriod = 100;      // cycles between analog samples: 10 us at 40 MHz
    static constexpr std::array<int, 3> kMove{30, -45, 20}; // degrees, after calibration
    static constexpr int kMoveTicks = 25;               // 0.5 s of 20 ms ticks

    explicit Bench(const ScopeOptions &o);

    // Runs to `end` in the master's 20 ms periods; the analog recorders are
    // finished there.
    void run(uint64_t end);

    pic18::SlaveRig &rig() { return *rig_; }
    const pic18::EdgeRecorder &pwm(int i) const { return *pwm_.at(static_cast<std::size_t>(i)); }
    std::vector<const pic18::EdgeRecorder *> digital() const;
    std::vector<const pic18::AnalogRecorder *> analog() const;
    // The traced signals in the order asked for.
    const std::vector<PlotTrace> &traces() const { return traces_; }
    bool commanding() const { return commanding_; }

private:
    const pic18::EdgeRecorder &pin_recorder(const std::string &name);
    pic18::AnalogNet &analog_net(const std::string &name);
    void command(uint64_t cycle);

    std::unique_ptr<pic18::SlaveRig> rig_;
    int scu_;
    bool commanding_;
    std::deque<pic18::EdgeRecorder> pins_; // deque: recorders stay put as it grows
    std::deque<pic18::AnalogRecorder> nets_;
    std::array<const pic18::EdgeRecorder *, 3> pwm_{};
    std::vector<PlotTrace> traces_;
};

} // namespace scope
