#include "kernel/sfr_bus.h"

#include <cstdio>
#include <stdexcept>

namespace pic18 {

namespace {
std::string hex(uint16_t addr) {
    char s[8];
    std::snprintf(s, sizeof s, "0x%03X", addr);
    return s;
}
} // namespace

void SfrBus::define(void *owner, std::initializer_list<SfrSpec> specs) {
    for (const SfrSpec &s : specs) {
        if (s.addr < kBase || s.addr >= kBase + regs_.size())
            throw std::logic_error("SFR table entry " + hex(s.addr) + " outside 0xF00..0xFFF");
        Reg &r = regs_[s.addr - kBase];
        if (r.owner)
            throw std::logic_error("SFR " + hex(s.addr) + " declared twice");
        if (s.bits.overlapping())
            throw std::logic_error("SFR " + hex(s.addr) + " gives a bit two access kinds");
        r = Reg{s.reset, SfrStore(s.bits), s.stable, owner, s.read, s.pre_write, s.write};
        update_plain(s.addr - kBase);
    }
}

void SfrBus::set_tracer(std::function<void(const SfrAccess &)> tracer) {
    tracer_ = std::move(tracer);
    for (std::size_t i = 0; i < regs_.size(); ++i)
        update_plain(i);
}

void SfrBus::update_plain(std::size_t i) {
    const Reg &r = regs_[i];
    plain_[i] = r.owner && !r.read && !tracer_ ? &r.value : nullptr;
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
    uint8_t new_value = r.store.apply(old_value, value);
    if (r.pre_write) [[unlikely]] {
        write_after_pre(r, addr, old_value, new_value);
        return;
    }
    r.value = new_value;
    if (r.write)
        r.write(r.owner, addr, old_value, new_value);
}

// Out of line, so that the common path saves no registers for the call.
void SfrBus::write_after_pre(Reg &r, uint16_t addr, uint8_t old_value, uint8_t new_value) {
    new_value = r.pre_write(r.owner, addr, old_value, new_value);
    r.value = new_value;
    if (r.write)
        r.write(r.owner, addr, old_value, new_value);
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
