// Firmware-in-the-loop helpers: load a test firmware built by
// pic18_add_firmware and run it on a simulated MCU.
#pragma once

#include "io/recorder.h"
#include "mcu/mcu.h"
#include "pic18/sfr_map.h"

#include <memory>
#include <string>
#include <vector>

namespace pic18::test {

inline std::shared_ptr<const FirmwareImage> firmware(const std::string &name) {
    return FirmwareImage::load(std::string(FIRMWARE_DIR) + "/fil_" + name + ".so");
}

inline McuConfig config(bool spin_ff = true, std::string name = "mcu0") { return McuConfig{name, 40e6, spin_ff}; }

// Cycles of the edges of one kind (rising if `rising`).
inline std::vector<uint64_t> edge_cycles(const EdgeRecorder &r, bool rising) {
    std::vector<uint64_t> out;
    for (const Edge &e : r.edges())
        if (e.level == rising)
            out.push_back(e.cycle);
    return out;
}

inline std::vector<uint64_t> differences(const std::vector<uint64_t> &v) {
    std::vector<uint64_t> out;
    for (std::size_t i = 1; i < v.size(); ++i)
        out.push_back(v[i] - v[i - 1]);
    return out;
}

struct TracedAccess {
    uint64_t cycle;
    SfrAccess access;
};

// Records every firmware SFR access with its cycle.
inline std::vector<TracedAccess> &trace(Mcu &m, std::vector<TracedAccess> &log) {
    m.bus().set_tracer([&m, &log](const SfrAccess &a) { log.push_back({m.now(), a}); });
    return log;
}

} // namespace pic18::test
