#include "slave_rig.h"

#include "protocol.h"
#include "slave_pins.h"

#include <algorithm>
#include <stdexcept>

namespace pic18 {

namespace {

std::string pwm_pin(int i) { return PIN_PWM_PORT_NAME + std::to_string(PIN_PWM_BIT(i)); }
std::string select_pin(int bit) { return "RC" + std::to_string(PIN_MUX_SHIFT + bit); }

void check(const SlaveRigConfig &c) {
    if (c.scu_id < 0 || c.scu_id >= PROTO_N_SCU)
        throw std::invalid_argument("slave rig: SCU id " + std::to_string(c.scu_id) + " is out of range 0..7");
    if (c.firmware.empty())
        throw std::invalid_argument("slave rig: no firmware file given");
}

ServoSpec preset(const std::map<std::string, ServoSpec> &presets, const std::string &name, const std::string &file) {
    auto it = presets.find(name);
    if (it != presets.end())
        return it->second;
    std::string known;
    for (const auto &[n, spec] : presets)
        known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("slave rig: unknown servo preset '" + name + "' (" + file + " has " + known + ")");
}

} // namespace

SlaveRig::SlaveRig(SlaveRigConfig config) : config_(std::move(config)) {
    check(config_);
    if (config_.presets_file.empty())
        config_.presets_file = SERVO_PRESETS_FILE;
    auto presets = load_servo_presets(config_.presets_file);
    std::array<ServoSpec, 3> specs;
    for (std::size_t i = 0; i < specs.size(); ++i)
        specs[i] = preset(presets, config_.servos[i], config_.presets_file);
    mcu_ = &system_.add(McuConfig{"slave", config_.fosc_hz, config_.spin_fast_forward},
                        FirmwareImage::load(config_.firmware));
    wire_mux();
    for (int i = 0; i < PROTO_N_SERVOS; ++i)
        servos_.push_back(std::make_unique<Servo>(specs[static_cast<std::size_t>(i)], mcu_->tcy_ps(),
                                                  mcu_->pin(pwm_pin(i)), mux_->channel(MUX_SERVO(i)),
                                                  config_.initial_deg[static_cast<std::size_t>(i)]));
    wire_feet();
    set_jumpers();
    master_ = std::make_unique<MasterStandin>(system_.enable_can(config_.can_bit_ns), mcu_->tcy_ps());
}

SlaveRig::~SlaveRig() = default;

void SlaveRig::wire_mux() {
    mux_ = std::make_unique<AnalogMux>(mcu_->core(), mcu_->tcy_ps(), mcu_->pin(select_pin(0)), mcu_->pin(select_pin(1)),
                                       mcu_->pin(select_pin(2)), mcu_->an(PIN_MUX_ADC_CHANNEL), nullptr, config_.mux);
    mux_->channel(kGroundedChannel).drive(0, 0.0, 0.0);
}

// The leg's sensor nets feed Y3..Y6: each drive is copied at its cycle.
// Without a leg the sensor inputs sit at 0 V behind the sensors' resistance.
void SlaveRig::wire_feet() {
    if (!config_.leg) {
        for (int i = 0; i < Leg::kSensors; ++i)
            mux_->channel(MUX_FORCE(i)).drive(0, 0.0, LegSpec{}.sensor_ohms);
        return;
    }
    leg_ = std::make_unique<Leg>(LegSpec{}, mcu_->tcy_ps(), *servos_[0], *servos_[1]);
    for (int i = 0; i < Leg::kSensors; ++i) {
        AnalogNet &from = leg_->sensor(i), &to = mux_->channel(MUX_FORCE(i));
        to.drive(0, from.current());
        from.listen([&from, &to](uint64_t cycle) { to.drive(cycle, from.current()); });
    }
}

// Jumper to 5 V for a 1 bit, to ground for a 0.
void SlaveRig::set_jumpers() {
    for (int bit = 0; bit < 3; ++bit)
        mcu_->pin("RA" + std::to_string(PIN_SCU_ID_SHIFT + bit)).drive_external(0, (config_.scu_id >> bit) & 1);
}

uint64_t SlaveRig::cycles_per_ms() const { return (1'000'000'000 + mcu_->tcy_ps() / 2) / mcu_->tcy_ps(); }

void SlaveRig::set_foot_forces(uint64_t cycle, const std::array<double, 4> &newtons) {
    if (!leg_)
        throw std::logic_error("slave rig: foot forces need the leg (SlaveRigConfig::leg)");
    if (cycle < now())
        throw std::logic_error("slave rig: foot forces at cycle " + std::to_string(cycle) + ", before now (" +
                               std::to_string(now()) + ")");
    leg_->set_foot_forces(cycle, newtons);
}

// Whole steps of the leg's load (decisions V8): the loads are set at each
// step's start, then firmware and bus run to its end.
void SlaveRig::run_until(uint64_t cycle) {
    uint64_t step = cycles_per_ms();
    while (now() < cycle) {
        if (leg_)
            leg_->advance_to(now());
        system_.run_until(std::min(cycle, (now() / step + 1) * step));
    }
}

void SlaveRig::run_for_ms(double ms) {
    if (!(ms >= 0))
        throw std::invalid_argument("slave rig: run_for_ms wants a duration >= 0");
    run_until(now() + static_cast<uint64_t>(std::llround(ms * static_cast<double>(cycles_per_ms()))));
}

} // namespace pic18
