// Timer1 (datasheet chapter "Timer1 Module"): a 16-bit counter clocked by
// Fosc/4 (TMR1CS=0) or by rising edges (TMR1CS=1) on RC0/T1CKI, or, with the
// Timer1 oscillator enabled (T1OSCEN=1), on RC1/T1OSI, through a 1:1..1:8
// prescaler.  TMR1IF on FFFFh->0000h.  RD16=1: TMR1H is a buffer, latched by
// a TMR1L read and loaded into the counter by a TMR1L write, so 16-bit reads
// and writes are coherent; RD16=0: TMR1H is the counter's high byte.  The
// count is computed from the cycle; the overflow is an event.
#pragma once

#include "kernel/core.h"
#include "kernel/pin.h"
#include "kernel/sfr_bus.h"
#include "periph/interrupts.h"
#include "periph/prescaler.h"

namespace pic18 {

class Timer1 {
public:
    Timer1(Core &core, SfrBus &bus, InterruptController &irq, Pin &t1cki, Pin &t1osi);

    // The counter as of now (tests and traces; no side effects on the buffer).
    uint16_t count();

private:
    uint8_t read_tmr1l(uint16_t addr);
    uint8_t read_tmr1h(uint16_t addr);
    void write_tmr1l(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_tmr1h(uint16_t addr, uint8_t old_value, uint8_t new_value);
    uint8_t catch_up(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_t1con(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void on_edge(uint64_t cycle, bool level, bool from_t1osi);
    static void on_overflow(void *self, uint64_t when);

    bool on() const;
    bool external() const;
    bool rd16() const;
    uint32_t prescale() const;
    void advance(uint64_t to);
    void add_clocks(uint64_t clocks);
    void load(uint16_t value);
    void reschedule();

    Core &core_;
    SfrBus &bus_;
    InterruptController &irq_;
    Event overflow_;
    uint16_t counter_ = 0;
    uint8_t tmr1h_buffer_ = 0;
    Prescaler prescaler_; // clocks counted towards the next increment
    uint64_t base_ = 0;   // counter_ and prescaler_ are as of this cycle
};

} // namespace pic18
