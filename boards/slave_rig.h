// A slave control unit on the bench: one PIC18F258 running the slave
// firmware, its 74HC4051 multiplexer, three RC servos (the first two the
// hip and knee of a leg with four foot force sensors), the SCU address
// jumpers, and a CAN bus with a MasterStandin on it.  The wiring is
// firmware/common/slave_pins.h.  The rig advances in steps of the leg's
// load step (1 ms) so the plant's gravity loads are set before the edges
// that use them.
#pragma once

#include "analog_mux.h"
#include "leg.h"
#include "master_standin.h"
#include "servo.h"
#include "system.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pic18 {

struct SlaveRigConfig {
    std::string firmware; // path of the slave firmware (.so from pic18_add_firmware)
    int scu_id = 0;       // 0..7, on the address jumpers RA1..RA3
    double fosc_hz = 40e6;
    bool spin_fast_forward = true;
    // Presets from plant/servos.conf (SERVO_PRESETS_FILE): hip, knee, third.
    std::array<std::string, 3> servos{"HS-645MG", "HS-645MG", "HS-311"};
    std::string presets_file;      // empty: the project's plant/servos.conf
    bool leg = true;               // false: three unloaded servos
    AnalogMuxSpec mux{};
    uint64_t can_bit_ns = 1000;    // 1 Mbit/s
    std::array<double, 3> initial_deg{0, 0, 0}; // servo angles at power-on
};

class SlaveRig {
public:
    static constexpr int kGroundedChannel = 7; // Y7, tied to 0 V

    // Throws std::invalid_argument for a bad configuration (SCU id, preset),
    // FirmwareError for an unusable firmware file, std::runtime_error for an
    // unreadable presets file; each a one-line reason.
    explicit SlaveRig(SlaveRigConfig config);
    ~SlaveRig();

    System &system() { return system_; }
    Mcu &mcu() { return *mcu_; }
    Servo &servo(int i) { return *servos_.at(static_cast<std::size_t>(i)); }
    Leg *leg() { return leg_.get(); }
    AnalogMux &mux() { return *mux_; }
    MasterStandin &master() { return *master_; }
    can::Bus &bus() { return *system_.can_bus(); }
    const SlaveRigConfig &config() const { return config_; }
    uint64_t now() const { return system_.now(); }
    uint64_t cycles_per_ms() const;

    // Foot sensor forces (N: FL, FR, RL, RR) from `cycle` on.
    void set_foot_forces(uint64_t cycle, const std::array<double, 4> &newtons);

    // Runs firmware, bus and plant to `cycle`; SimError if the firmware faults.
    void run_until(uint64_t cycle);
    void run_for_ms(double ms);

private:
    void wire_mux();
    void wire_feet();
    void set_jumpers();

    SlaveRigConfig config_;
    System system_;
    Mcu *mcu_ = nullptr;
    std::unique_ptr<AnalogMux> mux_;
    std::vector<std::unique_ptr<Servo>> servos_;
    std::unique_ptr<Leg> leg_;
    std::unique_ptr<MasterStandin> master_;
};

} // namespace pic18
