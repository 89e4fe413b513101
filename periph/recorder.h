// Records the edges of a pin with the cycle of each, for tests, the VCD
// writer and the pulse tables.
#pragma once

#include "pin.h"

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace pic18 {

struct Edge {
    uint64_t cycle;
    bool level;
};

class EdgeRecorder {
public:
    EdgeRecorder(Pin &pin, std::string label);
    const std::string &label() const { return label_; }
    bool initial() const { return initial_; }
    const std::vector<Edge> &edges() const { return edges_; }
    // Cycles between consecutive edges of one kind (rising->rising if rising).
    std::vector<uint64_t> intervals_between_edges() const;

private:
    std::string label_;
    bool initial_;
    std::vector<Edge> edges_;
};

// One VCD file with every recorder as a 1-bit wire; time unit 1 Tcy.
void write_vcd(std::ostream &out, uint64_t tcy_ps, const std::vector<const EdgeRecorder *> &recorders,
               uint64_t end_cycle);

} // namespace pic18
