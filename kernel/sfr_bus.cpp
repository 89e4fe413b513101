#include "kernel/sfr_bus.h"

#include <stdexcept>

namespace pic18 {

void SfrBus::define(void *owner, std::initializer_list<SfrSpec> specs) {
    for (const SfrSpec &s : specs) {
        if (s.addr < kBase)
            throw std::logic_error("SFR table entry below 0xF00");
        Reg &r = regs_[s.addr - kBase];
        if (r.owner)
            throw std::logic_error("SFR 0x" + std::to_string(s.addr) + " declared twice");
        r = Reg{owner, s.reset, s.writable, s.read, s.write, s.stable};
    }
}

uint8_t SfrBus::read(uint16_t addr) {
    Reg &r = regs_[(addr - kBase) & 0xFF];
    uint8_t v = 0; // unimplemented locations read as 0
    if (!r.owner)
        ++unimplemented_[addr];
    else
        v = r.read ? r.read(r.owner, addr) : r.value;
    if (tracer_)
        tracer_({addr, v, false});
    return v;
}

void SfrBus::write(uint16_t addr, uint8_t value) {
    if (tracer_)
        tracer_({addr, value, true});
    Reg &r = regs_[(addr - kBase) & 0xFF];
    if (!r.owner) {
        ++unimplemented_[addr];
        return;
    }
    uint8_t old_value = r.value;
    r.value = static_cast<uint8_t>((old_value & ~r.writable) | (value & r.writable));
    if (r.write)
        r.write(r.owner, addr, old_value, r.value);
}

void SfrBus::set_bit(uint16_t addr, unsigned bit, bool on) {
    uint8_t &v = regs_[addr - kBase].value;
    v = static_cast<uint8_t>(on ? (v | (1u << bit)) : (v & ~(1u << bit)));
}

bool SfrBus::stable(uint16_t addr) const {
    if (addr < kBase)
        return false;
    const Reg &r = regs_[addr - kBase];
    return !r.owner || r.stable;
}

} // namespace pic18
