#include "recorder.h"

#include "vcd.h"

#include <algorithm>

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

void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               uint64_t end_cycle) {
    VcdWriter vcd(out, tcy_ps);
    std::vector<int> ids;
    for (const EdgeRecorder *r : recorders)
        ids.push_back(vcd.add_wire(r->label(), r->initial() ? 1 : 0));
    struct Change {
        uint64_t cycle;
        std::size_t recorder;
        std::size_t index;
    };
    std::vector<Change> all;
    for (std::size_t r = 0; r < recorders.size(); ++r)
        for (std::size_t i = 0; i < recorders[r]->edges().size(); ++i)
            all.push_back({recorders[r]->edges()[i].cycle, r, i});
    std::stable_sort(all.begin(), all.end(), [](const Change &a, const Change &b) { return a.cycle < b.cycle; });
    for (const Change &c : all)
        vcd.change(c.cycle, ids[c.recorder], recorders[c.recorder]->edges()[c.index].level ? 1 : 0);
    vcd.finish(end_cycle);
}

} // namespace pic18
