// The slave firmware on the slave rig: variants built by tests/slave's
// CMakeLists (slave_firmware()), a commanded start (the first actuation
// packet ends the firmware's wait in calibration), and measurements from
// recorded pin edges.
#pragma once

#include "boards/slave_rig.h"
#include "io/recorder.h"

#include "protocol.h"
#include "slave_pins.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pic18::test {

constexpr uint64_t kTcyPerMs = 10000;   // 40 MHz
constexpr uint64_t kPeriodTcy = 200000; // 20 ms
constexpr uint8_t kOpenLoop = ACT0_PWM_ON | ACT0_FILTER_ON | NO_CONTROL;
// Calibration: first packet, 2 s settling, 25 periods of samples.
constexpr double kCalibratedMs = 2700;

inline std::string firmware_path(const std::string &name) { return std::string(FIRMWARE_DIR) + "/" + name + ".so"; }

inline SlaveRigConfig rig_config(const std::string &firmware, std::array<double, 3> initial = {0, 0, 0}) {
    SlaveRigConfig c;
    c.firmware = firmware_path(firmware);
    c.leg = false;
    c.initial_deg = initial;
    return c;
}

struct Pulse {
    uint64_t rise, fall;
    uint64_t width() const { return fall - rise; }
};

// Complete pulses (rise then fall) of a recorded pin.
inline std::vector<Pulse> pulses(const EdgeRecorder &r) {
    std::vector<Pulse> out;
    uint64_t rise = 0;
    bool high = false;
    for (const Edge &e : r.edges()) {
        if (e.level) {
            rise = e.cycle;
            high = true;
        } else if (high) {
            out.push_back({rise, e.cycle});
            high = false;
        }
    }
    return out;
}

// Pulses that rose at or after `from`.
inline std::vector<Pulse> pulses_from(const EdgeRecorder &r, uint64_t from) {
    std::vector<Pulse> out;
    for (const Pulse &p : pulses(r))
        if (p.rise >= from)
            out.push_back(p);
    return out;
}

struct PwmRecorders {
    std::array<std::unique_ptr<EdgeRecorder>, 3> channel;
    explicit PwmRecorders(SlaveRig &rig) {
        for (int i = 0; i < 3; ++i)
            channel[static_cast<std::size_t>(i)] = std::make_unique<EdgeRecorder>(
                rig.mcu().pin(PIN_PWM_PORT_NAME + std::to_string(PIN_PWM_BIT(i))), "pwm" + std::to_string(i));
    }
    const EdgeRecorder &operator[](int i) const { return *channel[static_cast<std::size_t>(i)]; }
};

} // namespace pic18::test
