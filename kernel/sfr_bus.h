// The SFR space 0xF00..0xFFF of one MCU.  Each peripheral declares its
// registers once, in a table of SfrSpec (address, reset value, what a write
// does to each bit, optional hooks), the way the datasheet's register
// summary and register diagrams read.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>

namespace pic18 {

// What a firmware write does to each bit of a register, as the datasheet's
// register diagrams mark it.  A bit in none of the masks is read-only (R, or
// U: unimplemented): writes leave it, only its peripheral changes it.
struct SfrBits {
    uint8_t rw = 0;         // R/W: takes the written value
    uint8_t clear_only = 0; // R/C: writing 0 clears it, writing 1 leaves it (RXFUL, RXB0OVFL)
    uint8_t w1c = 0;        // write-1-to-clear: writing 1 clears it, writing 0 leaves it

    // The register's value after firmware writes `written` over `old_value`.
    constexpr uint8_t store(uint8_t old_value, uint8_t written) const;
    constexpr SfrBits operator|(SfrBits o) const {
        return {static_cast<uint8_t>(rw | o.rw), static_cast<uint8_t>(clear_only | o.clear_only),
                static_cast<uint8_t>(w1c | o.w1c)};
    }
    // Whether some bit has two kinds (a mistake in a table).
    constexpr bool overlapping() const { return (rw & clear_only) | (rw & w1c) | (clear_only & w1c); }
};

// SfrBits as the masks a store takes, worked out once: SfrBus keeps these
// for every register, the store being on every firmware write.
struct SfrStore {
    uint8_t keep = 0xFF; // read-only bits
    uint8_t rw = 0;
    uint8_t w1c = 0;
    uint8_t clears = 0; // clear-only and write-1-to-clear bits

    constexpr SfrStore() = default;
    constexpr explicit SfrStore(SfrBits b)
        : keep(static_cast<uint8_t>(~(b.rw | b.clear_only | b.w1c))), rw(b.rw), w1c(b.w1c),
          clears(static_cast<uint8_t>(b.clear_only | b.w1c)) {}
    // A clear-only bit becomes old & written, a write-1-to-clear one old & ~written.
    constexpr uint8_t apply(uint8_t old_value, uint8_t written) const {
        return static_cast<uint8_t>((old_value & keep) | (written & rw) | (old_value & (written ^ w1c) & clears));
    }
};

constexpr uint8_t SfrBits::store(uint8_t old_value, uint8_t written) const {
    return SfrStore(*this).apply(old_value, written);
}

// Table entries: rw(0xBF), rw(0x30) | clear_only(0xC0), read_only.
constexpr SfrBits rw(uint8_t bits) { return {bits, 0, 0}; }
constexpr SfrBits clear_only(uint8_t bits) { return {0, bits, 0}; }
constexpr SfrBits w1c(uint8_t bits) { return {0, 0, bits}; }
constexpr SfrBits read_only{};

using SfrReadFn = uint8_t (*)(void *owner, uint16_t addr);
// Before the store: old_value is still the stored value, new_value what the
// bits give; returns the value to store.
using SfrPreWriteFn = uint8_t (*)(void *owner, uint16_t addr, uint8_t old_value, uint8_t new_value);
// After the store: new_value is the stored value.
using SfrWriteFn = void (*)(void *owner, uint16_t addr, uint8_t old_value, uint8_t new_value);

// A firmware write: the bits give the new value from the old one and the
// written one, pre_write may change it (a mode that locks the register) and
// may bring its peripheral up to now under the old value, then the value is
// stored and write reacts to it.
struct SfrSpec {
    uint16_t addr;
    uint8_t reset;                     // power-on value
    SfrBits bits;                      // what a firmware write does to each bit
    SfrReadFn read = nullptr;          // null: the stored value
    SfrWriteFn write = nullptr;        // called after the store
    bool stable = true;                // false: the value moves between events, or reading has a side effect
    SfrPreWriteFn pre_write = nullptr; // called before the store
};

// Hooks from member functions: rd<&Timer0::read_tmr0l>, wr<&Timer0::write_t0con>,
// pre<&Timer0::catch_up>.
template <class> struct member_owner;
template <class C, class R, class... A> struct member_owner<R (C::*)(A...)> { using type = C; };
template <auto M> uint8_t rd(void *o, uint16_t a) {
    return (static_cast<typename member_owner<decltype(M)>::type *>(o)->*M)(a);
}
template <auto M> void wr(void *o, uint16_t a, uint8_t old_value, uint8_t new_value) {
    (static_cast<typename member_owner<decltype(M)>::type *>(o)->*M)(a, old_value, new_value);
}
template <auto M> uint8_t pre(void *o, uint16_t a, uint8_t old_value, uint8_t new_value) {
    return (static_cast<typename member_owner<decltype(M)>::type *>(o)->*M)(a, old_value, new_value);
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

    // Peripheral side: the stored value, no hooks, every bit.
    uint8_t get(uint16_t addr) const { return regs_[addr - kBase].value; }
    void set(uint16_t addr, uint8_t value) { regs_[addr - kBase].value = value; }
    void set_bit(uint16_t addr, unsigned bit, bool on);
    // Where a register's value lives, for models that test it on hot paths.
    const uint8_t *cell(uint16_t addr) const { return &regs_[addr - kBase].value; }
    bool bit(uint16_t addr, unsigned bit) const { return (get(addr) >> bit) & 1; }

    // Every firmware access, in order (tests and debugging; costs nothing when unset).
    void set_tracer(std::function<void(const SfrAccess &)> tracer);
    // By register (addr - kBase): where the value of a plain one lives, one
    // whose read only returns it (defined, no read hook, no tracer set), or
    // null.  The firmware's stub reads these without calling read().
    const uint8_t *const *plain_reads() const { return plain_.data(); }

    bool stable(uint16_t addr) const;
    bool defined(uint16_t addr) const { return addr >= kBase && regs_[addr - kBase].owner; }
    // Accesses to addresses no model implements: address -> count.
    const std::map<uint16_t, uint64_t> &unimplemented_accesses() const { return unimplemented_; }

private:
    struct Reg {
        uint8_t value = 0;
        SfrStore store;
        bool stable = true;
        void *owner = nullptr;
        SfrReadFn read = nullptr;
        SfrPreWriteFn pre_write = nullptr;
        SfrWriteFn write = nullptr;
    };
    [[gnu::noinline]] static void write_after_pre(Reg &r, uint16_t addr, uint8_t old_value, uint8_t new_value);

    void update_plain(std::size_t i);

    std::array<Reg, 0x100> regs_{};
    std::array<const uint8_t *, 0x100> plain_{};
    std::map<uint16_t, uint64_t> unimplemented_;
    std::function<void(const SfrAccess &)> tracer_;
};

} // namespace pic18
