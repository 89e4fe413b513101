#include "io/recorder.h"

#include <algorithm>
#include <stdexcept>

namespace pic18 {

namespace {

[[noreturn]] void recorded_late(const std::string &label, const char *what, uint64_t cycle, uint64_t cut) {
    throw std::logic_error(label + ": " + what + " at cycle " + std::to_string(cycle) +
                           " was recorded after the recording was cut at cycle " + std::to_string(cut));
}

} // namespace

EdgeRecorder::EdgeRecorder(Pin &pin, std::string label) : label_(std::move(label)), initial_(pin.level()) {
    pin.listen([this](uint64_t cycle, bool level) { on_edge(cycle, level); });
}

// A pin listener runs on an MCU's fiber, where nothing may throw: a late
// edge is remembered and reported at the next cut.
void EdgeRecorder::on_edge(uint64_t cycle, bool level) {
    if (cycle < cut_ && !late_)
        late_ = cycle;
    edges_.push_back({cycle, level});
}

std::vector<uint64_t> EdgeRecorder::intervals_between_edges() const {
    std::vector<uint64_t> out;
    for (std::size_t i = 1; i < edges_.size(); ++i)
        out.push_back(edges_[i].cycle - edges_[i - 1].cycle);
    return out;
}

void EdgeRecorder::discard_before(uint64_t cycle) {
    if (late_)
        recorded_late(label_, "an edge", *late_, cut_);
    edges_.erase(edges_.begin(),
                 std::find_if(edges_.begin(), edges_.end(), [cycle](const Edge &e) { return e.cycle >= cycle; }));
    cut_ = std::max(cut_, cycle);
}

AnalogRecorder::AnalogRecorder(AnalogNet &net, std::string label, uint64_t period)
    : net_(net), label_(std::move(label)), period_(period) {
    if (period_ == 0)
        throw std::invalid_argument("AnalogRecorder: the sampling period is at least 1 cycle");
    samples_.push_back({0, net.current().open() ? 0.0 : net.voltage(0)});
    net.listen([this](uint64_t cycle) { on_change(cycle); });
}

void AnalogRecorder::on_change(uint64_t cycle) {
    sample_wave(net_.previous(), cycle);
    last_ = std::max(last_, cycle);
    if (!net_.current().open())
        add(cycle, net_.voltage(cycle));
}

// Every change so far has sampled the grid up to its cycle with the drive
// before it, so the grid points after the last one belong to the drive now.
void AnalogRecorder::sample_before(uint64_t cycle) {
    if (cycle == 0)
        return;
    sample_wave(net_.current(), cycle);
    last_ = std::max(last_, cycle - 1);
}

// The grid points after last_ and before `end`.
void AnalogRecorder::sample_wave(const AnalogNet::Drive &d, uint64_t end) {
    if (!d.wave || d.open())
        return;
    for (uint64_t c = (last_ / period_ + 1) * period_; c < end; c += period_)
        add(c, d.at(c));
}

void AnalogRecorder::add(uint64_t cycle, double volts) {
    if (cycle < cut_ && !late_)
        late_ = cycle;
    if (!samples_.empty() && samples_.back().cycle == cycle)
        samples_.pop_back();
    if (samples_.empty() || samples_.back().volts != volts)
        samples_.push_back({cycle, volts});
}

void AnalogRecorder::discard_before(uint64_t cycle) {
    if (late_)
        recorded_late(label_, "a sample", *late_, cut_);
    auto first_kept =
        std::find_if(samples_.begin(), samples_.end(), [cycle](const AnalogSample &s) { return s.cycle >= cycle; });
    if (first_kept != samples_.begin())
        samples_.erase(samples_.begin(), first_kept - 1);
    cut_ = std::max(cut_, cycle);
}

} // namespace pic18
