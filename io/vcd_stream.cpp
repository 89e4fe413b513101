#include "io/vcd_stream.h"

#include <algorithm>
#include <stdexcept>

namespace pic18 {

namespace {

// Checked before the writer exists: a writer destroyed unfinished writes its header.
uint64_t window_begin(uint64_t begin_cycle, uint64_t end_cycle) {
    if (begin_cycle >= end_cycle)
        throw std::invalid_argument("VcdStream: the window's begin must be before its end");
    return begin_cycle;
}

} // namespace

VcdStream::VcdStream(std::ostream &out, uint64_t tcy_ps, std::vector<const EdgeRecorder *> wires,
                     std::vector<const AnalogRecorder *> reals, uint64_t begin_cycle, uint64_t end_cycle)
    : vcd_(out, tcy_ps, window_begin(begin_cycle, end_cycle)), wires_(std::move(wires)), reals_(std::move(reals)),
      begin_(begin_cycle), end_(end_cycle) {
    for (const EdgeRecorder *r : wires_)
        wire_ids_.push_back(vcd_.add_wire(r->label(), r->initial() ? 1 : 0));
    for (const AnalogRecorder *a : reals_)
        real_ids_.push_back(vcd_.add_real(a->label(), a->samples().front().volts));
}

// The changes in [written_, before), ordered by cycle; at one cycle the
// order of the recorders and, within one, the order they came in.
void VcdStream::collect(uint64_t before) {
    batch_.clear();
    auto wanted = [&](uint64_t cycle) { return cycle >= written_ && cycle < before; };
    for (std::size_t w = 0; w < wires_.size(); ++w)
        for (std::size_t i = 0; i < wires_[w]->edges().size(); ++i)
            if (wanted(wires_[w]->edges()[i].cycle))
                batch_.push_back({wires_[w]->edges()[i].cycle, false, w, i});
    for (std::size_t r = 0; r < reals_.size(); ++r)
        for (std::size_t i = 0; i < reals_[r]->samples().size(); ++i)
            if (wanted(reals_[r]->samples()[i].cycle))
                batch_.push_back({reals_[r]->samples()[i].cycle, true, r, i});
    std::stable_sort(batch_.begin(), batch_.end(), [](const Change &a, const Change &b) { return a.cycle < b.cycle; });
}

// Changes before the window's begin are given at its begin, in time order:
// the last of them is the value its $dumpvars shows.
void VcdStream::write_before(uint64_t cycle) {
    uint64_t before = end_ == kNoEnd ? cycle : std::min(cycle, end_ + 1);
    if (before <= written_)
        return;
    collect(before);
    for (const Change &c : batch_) {
        uint64_t at = std::max(c.cycle, begin_);
        if (c.real)
            vcd_.change_real(at, real_ids_[c.var], reals_[c.var]->samples()[c.index].volts);
        else
            vcd_.change(at, wire_ids_[c.var], wires_[c.var]->edges()[c.index].level ? 1 : 0);
    }
    written_ = before;
}

void VcdStream::finish(uint64_t end_cycle) {
    uint64_t last = std::min(end_cycle, end_);
    write_before(last + 1);
    vcd_.finish(last);
}

void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               uint64_t end_cycle) {
    write_vcd(out, tcy_ps, recorders, {}, end_cycle);
}

void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               const std::vector<const AnalogRecorder *> &analog, uint64_t end_cycle) {
    write_vcd(out, tcy_ps, recorders, analog, 0, end_cycle);
}

void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               const std::vector<const AnalogRecorder *> &analog, uint64_t begin_cycle, uint64_t end_cycle) {
    VcdStream vcd(out, tcy_ps, recorders, analog, begin_cycle, end_cycle);
    vcd.finish(end_cycle);
}

} // namespace pic18
