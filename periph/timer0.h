// Timer0 (datasheet chapter "Timer0 Module"): 8- or 16-bit, clocked by Fosc/4
// or by T0CKI (RA4) edges, through an optional 1:2..1:256 prescaler.
// TMR0IF on FFh->00h (FFFFh->0000h).  In 16-bit mode TMR0H is a buffer: a
// TMR0L read latches the high byte into it, a TMR0L write loads it into the
// counter.  A write to TMR0L clears the prescaler and inhibits counting for
// the next two Tcy.  The count is computed from the cycle, never stepped.
#pragma once

#include "kernel/core.h"
#include "kernel/pin.h"
#include "kernel/sfr_bus.h"
#include "periph/interrupts.h"
#include "periph/prescaler.h"

namespace pic18 {

class Timer0 {
public:
    static constexpr uint64_t kWriteInhibit = 2;

    Timer0(Core &core, SfrBus &bus, InterruptController &irq, Pin &t0cki);

    // The 16-bit counter as of now (for tests and traces; no side effects).
    uint16_t count();

private:
    uint8_t read_tmr0l(uint16_t addr);
    uint8_t read_tmr0h(uint16_t addr);
    void write_tmr0l(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_tmr0h(uint16_t addr, uint8_t old_value, uint8_t new_value);
    uint8_t catch_up(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_t0con(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void on_t0cki(uint64_t cycle, bool level);
    static void on_overflow(void *self, uint64_t when);

    bool on() const;
    bool eight_bit() const;
    bool external() const;
    uint32_t prescale() const;
    uint32_t modulus() const { return eight_bit() ? 0x100 : 0x10000; }
    void advance(uint64_t to);
    void add_clocks(uint64_t clocks);
    void reschedule();

    Core &core_;
    SfrBus &bus_;
    InterruptController &irq_;
    Event overflow_;
    uint16_t counter_ = 0;
    uint8_t tmr0h_buffer_ = 0;
    Prescaler prescaler_;        // Tcy or T0CKI edges counted towards the next increment
    uint64_t base_ = 0;          // counter_ and prescaler_ are as of this cycle
    uint64_t inhibit_until_ = 0; // no counting up to and including this cycle
};

} // namespace pic18
