// Timer2 (datasheet chapter "Timer2 Module"): an 8-bit counter clocked by
// Fosc/4 through a 1:1/1:4/1:16 prescaler.  When TMR2 equals PR2 the next
// increment clears TMR2 and clocks the 1:1..1:16 postscaler, whose output
// sets TMR2IF: one flag every (PR2+1) x prescale x postscale Tcy.  A write to
// TMR2 or T2CON clears both the prescaler and the postscaler.  The count is
// computed from the cycle; the next flag is an event.
#pragma once

#include "kernel/core.h"
#include "kernel/sfr_bus.h"
#include "periph/interrupts.h"
#include "periph/prescaler.h"

namespace pic18 {

class Timer2 {
public:
    Timer2(Core &core, SfrBus &bus, InterruptController &irq);

    // TMR2 as of now (tests and traces).
    uint8_t count();

private:
    uint8_t read_tmr2(uint16_t addr);
    void write_tmr2(uint16_t addr, uint8_t old_value, uint8_t new_value);
    uint8_t catch_up(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_t2con(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_pr2(uint16_t addr, uint8_t old_value, uint8_t new_value);
    static void on_postscaler(void *self, uint64_t when);

    bool on() const;
    uint32_t prescale() const;
    uint32_t postscale() const;
    uint32_t period() const; // PR2 + 1 increments from one match reset to the next
    uint64_t increments_to_match() const;
    void advance(uint64_t to);
    void add_increments(uint64_t increments);
    void restart(uint8_t value);
    void reschedule();

    Core &core_;
    SfrBus &bus_;
    InterruptController &irq_;
    Event flag_;
    uint8_t counter_ = 0;
    Prescaler prescaler_;     // Tcy counted towards the next increment
    uint32_t postscaler_ = 0; // match resets counted towards the next TMR2IF
    uint64_t base_ = 0;       // the state above is as of this cycle
};

} // namespace pic18
