// The SFR space 0xF00..0xFFF of one MCU.  Each peripheral declares its
// registers once, in a table of SfrSpec (address, reset value, writable bits,
// optional hooks), the way the datasheet's register summary reads.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>

namespace pic18 {

using SfrReadFn = uint8_t (*)(void *owner, uint16_t addr);
using SfrWriteFn = void (*)(void *owner, uint16_t addr, uint8_t old_value, uint8_t new_value);

struct SfrSpec {
    uint16_t addr;
    uint8_t reset;             // power-on value
    uint8_t writable;          // bits firmware writes change; the others keep their value
    SfrReadFn read = nullptr;  // null: the stored value
    SfrWriteFn write = nullptr; // called after the masked store
    bool stable = true;        // false: the value moves between events, or reading has a side effect
};

// Hooks from member functions: rd<&Timer0::read_tmr0l>, wr<&Timer0::write_t0con>.
template <class> struct member_owner;
template <class C, class R, class... A> struct member_owner<R (C::*)(A...)> { using type = C; };
template <auto M> uint8_t rd(void *o, uint16_t a) {
    return (static_cast<typename member_owner<decltype(M)>::type *>(o)->*M)(a);
}
template <auto M> void wr(void *o, uint16_t a, uint8_t old_value, uint8_t new_value) {
    (static_cast<typename member_owner<decltype(M)>::type *>(o)->*M)(a, old_value, new_value);
}

// One firmware access, for tracing.
struct SfrAccess {
    uint16_t addr;
    uint8_t value; // read: what the firmware got; write: what it wrote
    bool write;
};

class SfrBus {
public:
    static constexpr uint16_t kBase = 0xF00;

    void define(void *owner, std::initializer_list<SfrSpec> specs);

    // Firmware side: hooks run.
    uint8_t read(uint16_t addr);
    void write(uint16_t addr, uint8_t value);

    // Peripheral side: the stored value, no hooks.
    uint8_t get(uint16_t addr) const { return regs_[addr - kBase].value; }
    void set(uint16_t addr, uint8_t value) { regs_[addr - kBase].value = value; }
    void set_bit(uint16_t addr, unsigned bit, bool on);
    // Where a register's value lives, for models that test it on hot paths.
    const uint8_t *cell(uint16_t addr) const { return &regs_[addr - kBase].value; }
    bool bit(uint16_t addr, unsigned bit) const { return (get(addr) >> bit) & 1; }

    // Every firmware access, in order (tests and debugging; costs nothing when unset).
    void set_tracer(std::function<void(const SfrAccess &)> tracer) { tracer_ = std::move(tracer); }

    bool stable(uint16_t addr) const;
    bool defined(uint16_t addr) const { return addr >= kBase && regs_[addr - kBase].owner; }
    // Accesses to addresses no model implements: address -> count.
    const std::map<uint16_t, uint64_t> &unimplemented_accesses() const { return unimplemented_; }

private:
    struct Reg {
        void *owner = nullptr;
        uint8_t value = 0;
        uint8_t writable = 0;
        SfrReadFn read = nullptr;
        SfrWriteFn write = nullptr;
        bool stable = true;
    };
    std::array<Reg, 0x100> regs_{};
    std::map<uint16_t, uint64_t> unimplemented_;
    std::function<void(const SfrAccess &)> tracer_;
};

} // namespace pic18
