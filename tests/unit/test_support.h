// Helpers for register-level tests: an MCU without firmware, driven from the
// test at chosen cycles.
#pragma once

#include "mcu/mcu.h"
#include "pic18/sfr_map.h"

namespace pic18::test {

inline McuConfig bare_config() { return McuConfig{"mcu0", 40e6, true}; }

// Advance to `cycle` (events on the way fire) and write as firmware would.
inline void write_at(Mcu &m, uint64_t cycle, uint16_t addr, uint8_t value) {
    m.run_until(cycle);
    m.bus().write(addr, value);
}

inline uint8_t read_at(Mcu &m, uint64_t cycle, uint16_t addr) {
    m.run_until(cycle);
    return m.bus().read(addr);
}

} // namespace pic18::test
