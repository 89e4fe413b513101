#include "bench.h"

#include "protocol.h"
#include "slave_pins.h"

#include <algorithm>
#include <map>

namespace scope {

namespace {

pic18::SlaveRigConfig rig_config(const ScopeOptions &o) {
    pic18::SlaveRigConfig c;
    c.firmware = o.firmware;
    c.scu_id = o.scu;
    c.spin_fast_forward = o.spin_fast_forward;
    return c;
}

} // namespace

Bench::Bench(const ScopeOptions &o)
    : rig_(std::make_unique<pic18::SlaveRig>(rig_config(o))), scu_(o.scu), commanding_(o.board == "slave") {
    for (int i = 0; i < 3; ++i)
        pwm_[static_cast<std::size_t>(i)] = &pin_recorder("RC" + std::to_string(i));
    for (const std::string &s : o.signals) {
        if (is_pin_name(s))
            traces_.push_back({s, &pin_recorder(s), nullptr});
        else
            traces_.push_back({s, nullptr, &nets_.emplace_back(analog_net(s), s, kAnalogPeriod)});
    }
}

const pic18::EdgeRecorder &Bench::pin_recorder(const std::string &name) {
    for (const pic18::EdgeRecorder &r : pins_)
        if (r.label() == name)
            return r;
    return pins_.emplace_back(rig_->mcu().pin(name), name);
}

// AN0 is the pin; the others are multiplexer inputs (slave_pins.h).
pic18::AnalogNet &Bench::analog_net(const std::string &name) {
    static const std::map<std::string, int> inputs{
        {"servo0", MUX_SERVO(0)}, {"servo1", MUX_SERVO(1)}, {"servo2", MUX_SERVO(2)}, {"FL", MUX_FORCE(0)},
        {"FR", MUX_FORCE(1)},     {"RL", MUX_FORCE(2)},     {"RR", MUX_FORCE(3)}};
    if (name == "AN0")
        return rig_->mcu().an(PIN_MUX_ADC_CHANNEL);
    return rig_->mux().channel(inputs.at(name));
}

std::vector<const pic18::EdgeRecorder *> Bench::digital() const {
    std::vector<const pic18::EdgeRecorder *> out;
    for (const PlotTrace &t : traces_)
        if (t.digital)
            out.push_back(t.digital);
    return out;
}

std::vector<const pic18::AnalogRecorder *> Bench::analog() const {
    std::vector<const pic18::AnalogRecorder *> out;
    for (const PlotTrace &t : traces_)
        if (t.analog)
            out.push_back(t.analog);
    return out;
}

// A master's period: PWM on under position control, the home positions
// until the slave's sensor packet 0 reports it calibrated, then the move.
void Bench::command(uint64_t cycle) {
    auto last = rig_->master().last_sensor0(scu_);
    bool calibrated = last && (last->state & STATE_CALIBRATED);
    uint8_t flags = ACT0_PWM_ON | LOCOMOTION_CONTROL;
    if (calibrated)
        rig_->master().actuate(cycle, scu_, flags, kMove, {kMoveTicks, kMoveTicks, kMoveTicks});
    else
        rig_->master().actuate(cycle, scu_, flags, {0, 0, 0});
}

// The first packet goes one period in, once the slave is on the bus.
void Bench::run(uint64_t end) {
    uint64_t period = 20 * rig_->cycles_per_ms();
    while (rig_->now() < end) {
        uint64_t t = rig_->now();
        if (commanding_ && t > 0 && t % period == 0)
            command(t);
        rig_->run_until(std::min(end, (t / period + 1) * period));
    }
    for (pic18::AnalogRecorder &r : nets_)
        r.finish(end);
}

} // namespace scope
