// The SFR table itself: what each access kind does to a firmware write, and
// the order of the hooks around the store.  A bare SfrBus with a small owner
// standing in for a peripheral.
#include "kernel/sfr_bus.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

using namespace pic18;

namespace {

constexpr uint16_t kReg = 0xF80;

// Records what its hooks saw; its pre-write hook stores what `veto` says.
struct Owner {
    SfrBus *bus = nullptr;
    std::vector<std::string> calls;
    uint8_t pre_old = 0, pre_new = 0, stored_during_pre = 0;
    uint8_t write_old = 0, write_new = 0, stored_during_write = 0;
    bool veto = false;

    uint8_t before(uint16_t addr, uint8_t old_value, uint8_t new_value) {
        calls.push_back("pre_write");
        pre_old = old_value, pre_new = new_value, stored_during_pre = bus->get(addr);
        return veto ? old_value : new_value;
    }
    void after(uint16_t addr, uint8_t old_value, uint8_t new_value) {
        calls.push_back("write");
        write_old = old_value, write_new = new_value, stored_during_write = bus->get(addr);
    }
};

// One register with `bits`, reset value `reset`; firmware writes `written`.
uint8_t after_write(SfrBits bits, uint8_t reset, uint8_t written) {
    SfrBus bus;
    int owner = 0;
    bus.define(&owner, {{kReg, reset, bits}});
    bus.write(kReg, written);
    return bus.read(kReg);
}

} // namespace

TEST(SfrBus, ReadWriteBitsTakeTheWrittenValue) {
    EXPECT_EQ(after_write(rw(0xFF), 0x00, 0xA5), 0xA5);
    EXPECT_EQ(after_write(rw(0xFF), 0xFF, 0x5A), 0x5A);
}

// Bits outside every mask keep their value, whether written 0 or 1.
TEST(SfrBus, ReadOnlyBitsKeepTheirValue) {
    EXPECT_EQ(after_write(read_only, 0x3C, 0xC3), 0x3C);
    EXPECT_EQ(after_write(read_only, 0x3C, 0x00), 0x3C);
    // rw(0x0F): the low nibble takes 0x5 from 0xA5, the high keeps reset's 0xC.
    EXPECT_EQ(after_write(rw(0x0F), 0xC0, 0xA5), 0xC5);
}

// R/C: writing 0 clears, writing 1 leaves the bit as it was (set or clear).
TEST(SfrBus, ClearOnlyBitsClearOnZeroAndIgnoreOne) {
    EXPECT_EQ(after_write(clear_only(0xFF), 0xF0, 0xFF), 0xF0); // 1s leave: no bit gets set
    EXPECT_EQ(after_write(clear_only(0xFF), 0xF0, 0x00), 0x00); // 0s clear
    EXPECT_EQ(after_write(clear_only(0xFF), 0xF0, 0x3C), 0x30); // 0xF0 & 0x3C
}

// W1C: writing 1 clears, writing 0 leaves the bit as it was.
TEST(SfrBus, WriteOneToClearBitsClearOnOneAndIgnoreZero) {
    EXPECT_EQ(after_write(w1c(0xFF), 0xF0, 0x00), 0xF0); // 0s leave
    EXPECT_EQ(after_write(w1c(0xFF), 0x0F, 0xFF), 0x00); // 1s clear, none get set
    EXPECT_EQ(after_write(w1c(0xFF), 0xF0, 0x3C), 0xC0); // 0xF0 & ~0x3C
}

// Kinds mix bit by bit in one register: two clear-only flags (as COMSTAT's
// overflow bits), a read-write field, a write-1-to-clear bit, read-only bits.
TEST(SfrBus, KindsCombineBitByBit) {
    SfrBits bits = clear_only(0xC0) | rw(0x30) | w1c(0x08); // bits 2..0 read-only
    // From 0xCF (7, 6, 3..0 set): bit 7 written 1 stays, bit 6 written 0
    // clears, 5:4 take 01, bit 3 written 1 clears, 2..0 (written 000) stay.
    EXPECT_EQ(after_write(bits, 0xCF, 0x98), 0x97);
    EXPECT_EQ(bits.store(0xCF, 0x98), 0x97);
}

// The peripheral side sets any bit, whatever firmware may write to it.
TEST(SfrBus, PeripheralSetsReadOnlyAndClearOnlyBits) {
    SfrBus bus;
    int owner = 0;
    bus.define(&owner, {{kReg, 0x00, clear_only(0x80)}});
    bus.set_bit(kReg, 7, true);
    bus.set_bit(kReg, 0, true);
    EXPECT_EQ(bus.read(kReg), 0x81);
    bus.write(kReg, 0x01); // clears bit 7; bit 0 is read-only and stays
    EXPECT_EQ(bus.read(kReg), 0x01);
}

// pre_write sees the stored (old) value and the value the bits give, with
// the old value still in place; write then sees the stored result.
TEST(SfrBus, PreWriteSeesOldAndNewBeforeTheStoreWriteAfter) {
    SfrBus bus;
    Owner o{&bus};
    bus.define(&o, {{.addr = kReg,
                     .reset = 0x81,
                     .bits = rw(0x0F),
                     .write = wr<&Owner::after>,
                     .pre_write = pre<&Owner::before>}});
    bus.write(kReg, 0x7A);
    EXPECT_EQ(o.calls, (std::vector<std::string>{"pre_write", "write"}));
    EXPECT_EQ(o.pre_old, 0x81);
    EXPECT_EQ(o.pre_new, 0x8A); // high nibble read-only: 0x8_ from the reset, low 0xA written
    EXPECT_EQ(o.stored_during_pre, 0x81);
    EXPECT_EQ(o.write_old, 0x81);
    EXPECT_EQ(o.write_new, 0x8A);
    EXPECT_EQ(o.stored_during_write, 0x8A);
    EXPECT_EQ(bus.read(kReg), 0x8A);
}

// What pre_write returns is stored: here it keeps the old value (a register
// locked outside a mode, as BRGCON outside configuration mode).
TEST(SfrBus, PreWriteDecidesTheStoredValue) {
    SfrBus bus;
    Owner o{&bus};
    o.veto = true;
    bus.define(&o, {{.addr = kReg,
                     .reset = 0x12,
                     .bits = rw(0xFF),
                     .write = wr<&Owner::after>,
                     .pre_write = pre<&Owner::before>}});
    bus.write(kReg, 0x34);
    EXPECT_EQ(bus.read(kReg), 0x12);
    EXPECT_EQ(o.write_old, 0x12);
    EXPECT_EQ(o.write_new, 0x12);
}

TEST(SfrBus, WriteHookAloneRunsAfterTheStore) {
    SfrBus bus;
    Owner o{&bus};
    bus.define(&o, {{kReg, 0x00, rw(0xFF), nullptr, wr<&Owner::after>}});
    bus.write(kReg, 0x55);
    EXPECT_EQ(o.calls, (std::vector<std::string>{"write"}));
    EXPECT_EQ(o.stored_during_write, 0x55);
}

TEST(SfrBus, BadTablesAreClearErrors) {
    SfrBus bus;
    int owner = 0;
    try {
        bus.define(&owner, {{kReg, 0x00, rw(0x81) | clear_only(0x80)}});
        FAIL() << "a bit with two access kinds was accepted";
    } catch (const std::logic_error &e) {
        EXPECT_STREQ(e.what(), "SFR 0xF80 gives a bit two access kinds");
    }
    bus.define(&owner, {{kReg, 0x00, rw(0xFF)}});
    try {
        bus.define(&owner, {{kReg, 0x00, rw(0xFF)}});
        FAIL() << "a register declared twice was accepted";
    } catch (const std::logic_error &e) {
        EXPECT_STREQ(e.what(), "SFR 0xF80 declared twice");
    }
    EXPECT_THROW(bus.define(&owner, {{0xEFF, 0x00, rw(0xFF)}}), std::logic_error);
    EXPECT_THROW(bus.define(&owner, {{0x1000, 0x00, rw(0xFF)}}), std::logic_error);
}

namespace {
uint8_t read_hook(void *, uint16_t) { return 0x99; }
} // namespace

// The table the firmware's stub reads plain registers from: a register with
// no read hook points at its value (which the peripheral and writes keep
// current), one with a hook or none defined is null, and so is every one
// while a tracer wants to see each read.
TEST(SfrBus, PlainReadsPointAtTheValuesOfRegistersWithoutAReadHook) {
    SfrBus bus;
    int owner = 0;
    bus.define(&owner, {{kReg, 0x12, rw(0xFF)}, {kReg + 1, 0, rw(0xFF), &read_hook}});
    const uint8_t *const *plain = bus.plain_reads();
    ASSERT_NE(plain[kReg - SfrBus::kBase], nullptr);
    EXPECT_EQ(*plain[kReg - SfrBus::kBase], 0x12);
    bus.write(kReg, 0x34);
    EXPECT_EQ(*plain[kReg - SfrBus::kBase], 0x34);
    bus.set(kReg, 0x56);
    EXPECT_EQ(*plain[kReg - SfrBus::kBase], bus.read(kReg));
    EXPECT_EQ(plain[kReg + 1 - SfrBus::kBase], nullptr);
    EXPECT_EQ(plain[kReg + 2 - SfrBus::kBase], nullptr);

    std::vector<SfrAccess> seen;
    bus.set_tracer([&seen](const SfrAccess &a) { seen.push_back(a); });
    EXPECT_EQ(plain[kReg - SfrBus::kBase], nullptr);
    bus.set_tracer(nullptr);
    EXPECT_NE(plain[kReg - SfrBus::kBase], nullptr);
    EXPECT_EQ(plain[kReg + 1 - SfrBus::kBase], nullptr);
}
