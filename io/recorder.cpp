#include "io/recorder.h"

#include "io/vcd.h"

#include <algorithm>
#include <stdexcept>

namespace pic18 {

EdgeRecorder::EdgeRecorder(Pin &pin, std::string label) : label_(std::move(label)), initial_(pin.level()) {
    pin.listen([this](uint64_t cycle, bool level) { edges_.push_back({cycle, level}); });
}

std::vector<uint64_t> EdgeRecorder::intervals_between_edges() const {
    std::vector<uint64_t> out;
    for (std::size_t i = 1; i < edges_.size(); ++i)
        out.push_back(edges_[i].cycle - edges_[i - 1].cycle);
    return out;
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

void AnalogRecorder::finish(uint64_t end_cycle) {
    sample_wave(net_.current(), end_cycle + 1);
    last_ = std::max(last_, end_cycle);
}

// The grid points after the last change and before `end`.
void AnalogRecorder::sample_wave(const AnalogNet::Drive &d, uint64_t end) {
    if (!d.wave || d.open())
        return;
    for (uint64_t c = (last_ / period_ + 1) * period_; c < end; c += period_)
        add(c, d.at(c));
}

void AnalogRecorder::add(uint64_t cycle, double volts) {
    if (!samples_.empty() && samples_.back().cycle == cycle)
        samples_.pop_back();
    if (samples_.empty() || samples_.back().volts != volts)
        samples_.push_back({cycle, volts});
}

void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               uint64_t end_cycle) {
    write_vcd(out, tcy_ps, recorders, {}, end_cycle);
}

namespace {

// One value change: a wire's edge (analog false) or an analog sample.
struct Change {
    uint64_t cycle;
    bool analog;
    std::size_t recorder;
    std::size_t index;
};

std::vector<Change> changes(const std::vector<const EdgeRecorder *> &recorders,
                            const std::vector<const AnalogRecorder *> &analog) {
    std::vector<Change> all;
    for (std::size_t r = 0; r < recorders.size(); ++r)
        for (std::size_t i = 0; i < recorders[r]->edges().size(); ++i)
            all.push_back({recorders[r]->edges()[i].cycle, false, r, i});
    for (std::size_t r = 0; r < analog.size(); ++r)
        for (std::size_t i = 1; i < analog[r]->samples().size(); ++i)
            all.push_back({analog[r]->samples()[i].cycle, true, r, i});
    std::stable_sort(all.begin(), all.end(), [](const Change &a, const Change &b) { return a.cycle < b.cycle; });
    return all;
}

} // namespace

void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               const std::vector<const AnalogRecorder *> &analog, uint64_t end_cycle) {
    write_vcd(out, tcy_ps, recorders, analog, 0, end_cycle);
}

namespace {

// The levels in force just before `cycle`: what the window's $dumpvars shows.
bool level_before(const EdgeRecorder &r, uint64_t cycle) {
    bool level = r.initial();
    for (const Edge &e : r.edges()) {
        if (e.cycle >= cycle)
            break;
        level = e.level;
    }
    return level;
}

double volts_before(const AnalogRecorder &r, uint64_t cycle) {
    double volts = r.samples().front().volts;
    for (const AnalogSample &s : r.samples()) {
        if (s.cycle >= cycle)
            break;
        volts = s.volts;
    }
    return volts;
}

} // namespace

void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               const std::vector<const AnalogRecorder *> &analog, uint64_t begin_cycle, uint64_t end_cycle) {
    if (begin_cycle >= end_cycle)
        throw std::invalid_argument("write_vcd: the window's begin must be before its end");
    VcdWriter vcd(out, tcy_ps, begin_cycle);
    std::vector<int> wires, reals;
    for (const EdgeRecorder *r : recorders)
        wires.push_back(vcd.add_wire(r->label(), level_before(*r, begin_cycle) ? 1 : 0));
    for (const AnalogRecorder *a : analog)
        reals.push_back(vcd.add_real(a->label(), volts_before(*a, begin_cycle)));
    for (const Change &c : changes(recorders, analog)) {
        if (c.cycle < begin_cycle)
            continue;
        if (c.cycle > end_cycle)
            break;
        if (c.analog)
            vcd.change_real(c.cycle, reals[c.recorder], analog[c.recorder]->samples()[c.index].volts);
        else
            vcd.change(c.cycle, wires[c.recorder], recorders[c.recorder]->edges()[c.index].level ? 1 : 0);
    }
    vcd.finish(end_cycle);
}

} // namespace pic18
