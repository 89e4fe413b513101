#include "boards/robot.h"

#include <stdexcept>

namespace pic18 {

namespace {

std::shared_ptr<const FirmwareImage> load(const std::string &path, const char *which) {
    if (path.empty())
        throw std::invalid_argument(std::string("robot: no ") + which + " firmware file given");
    return FirmwareImage::load(path);
}

} // namespace

// The master is node 0 and runs first in each window; the units follow as
// nodes 1..8 in SCU order (every MCU joins the system before the bus, B22).
Robot::Robot(const RobotConfig &config) {
    auto master_image = load(config.master_firmware, "master");
    auto slave_image = load(config.slave_firmware, "slave");
    master_ = &system_.add(McuConfig{"master", config.fosc_hz, config.spin_fast_forward}, master_image);
    SlaveRigConfig defaults; // the bench's servos, leg and multiplexer
    for (int scu = 0; scu < kUnits; ++scu) {
        Mcu &m =
            system_.add(McuConfig{"scu" + std::to_string(scu), config.fosc_hz, config.spin_fast_forward}, slave_image);
        units_.push_back(std::make_unique<SlaveUnit>(m, slave_unit_spec(defaults, scu)));
    }
    system_.enable_can(config.can_bit_ns);
}

Robot::~Robot() = default;

uint64_t Robot::cycles_per_ms() const {
    uint64_t tcy_ps = master_->tcy_ps();
    return (1'000'000'000 + tcy_ps / 2) / tcy_ps;
}

// As SlaveRig::run_until: each unit's leg loads are set at every step's
// start, then every MCU runs to the step's end.
void Robot::run_until(uint64_t cycle) {
    uint64_t step = cycles_per_ms();
    while (now() < cycle) {
        for (auto &u : units_)
            u->advance_plant(now());
        system_.run_until(std::min(cycle, (now() / step + 1) * step));
    }
}

} // namespace pic18
