#include "periph/timer0.h"

#include "pic18/sfr_map.h"

#include <algorithm>

namespace pic18 {

namespace b = pic18::bits;

Timer0::Timer0(Core &core, SfrBus &bus, InterruptController &irq, Pin &t0cki)
    : core_(core), bus_(bus), irq_(irq), overflow_(this, &Timer0::on_overflow) {
    // T0CON resets to 0xFF: on, 8-bit, T0CKI clock, prescaler bypassed.
    bus_.define(this, {
                          {.addr = sfr::T0CON,
                           .reset = 0xFF,
                           .bits = rw(0xFF),
                           .write = wr<&Timer0::write_t0con>,
                           .pre_write = pre<&Timer0::catch_up>},
                          {sfr::TMR0L, 0x00, rw(0xFF), rd<&Timer0::read_tmr0l>, wr<&Timer0::write_tmr0l>, false},
                          {sfr::TMR0H, 0x00, rw(0xFF), rd<&Timer0::read_tmr0h>, wr<&Timer0::write_tmr0h>},
                      });
    t0cki.listen([this](uint64_t cycle, bool level) { on_t0cki(cycle, level); });
}

bool Timer0::on() const { return bus_.bit(sfr::T0CON, b::T0CON::TMR0ON); }
bool Timer0::eight_bit() const { return bus_.bit(sfr::T0CON, b::T0CON::T08BIT); }
bool Timer0::external() const { return bus_.bit(sfr::T0CON, b::T0CON::T0CS); }

uint32_t Timer0::prescale() const {
    uint8_t t0con = bus_.get(sfr::T0CON);
    if ((t0con >> b::T0CON::PSA) & 1)
        return 1;
    return 2u << (t0con & 0x07);
}

// Count the prescaler input clocks between base_ and `to`.
void Timer0::advance(uint64_t to) {
    if (to <= base_)
        return;
    if (on() && !external()) {
        uint64_t from = std::max(base_, inhibit_until_);
        if (to > from)
            add_clocks(to - from);
    }
    base_ = to;
}

void Timer0::add_clocks(uint64_t clocks) {
    uint64_t increments = prescaler_.count(clocks);
    if (eight_bit())
        counter_ = static_cast<uint16_t>((counter_ & 0xFF00) | ((counter_ + increments) & 0xFF));
    else
        counter_ = static_cast<uint16_t>(counter_ + increments);
}

uint16_t Timer0::count() {
    advance(core_.now());
    return counter_;
}

// Internal clock: the overflow is the cycle where the increments still
// missing have all been counted.
void Timer0::reschedule() {
    if (!on() || external()) {
        core_.cancel(overflow_);
        return;
    }
    uint32_t m = modulus();
    uint64_t increments = m - (counter_ & (m - 1));
    core_.schedule(overflow_, std::max(base_, inhibit_until_) + prescaler_.clocks_to(increments));
}

void Timer0::on_overflow(void *self, uint64_t when) {
    auto *t = static_cast<Timer0 *>(self);
    t->advance(when);
    t->irq_.raise(Irq::TMR0);
    t->reschedule();
}

void Timer0::on_t0cki(uint64_t cycle, bool level) {
    bool falling_edge_mode = bus_.bit(sfr::T0CON, b::T0CON::T0SE);
    if (!on() || !external() || level == falling_edge_mode)
        return;
    advance(cycle);
    uint16_t before = counter_;
    add_clocks(1);
    uint32_t m = modulus();
    if ((counter_ & (m - 1)) == 0 && (before & (m - 1)) == m - 1)
        irq_.raise(Irq::TMR0);
}

uint8_t Timer0::read_tmr0l(uint16_t) {
    advance(core_.now());
    if (!eight_bit())
        tmr0h_buffer_ = static_cast<uint8_t>(counter_ >> 8);
    return static_cast<uint8_t>(counter_);
}

uint8_t Timer0::read_tmr0h(uint16_t) { return tmr0h_buffer_; }

void Timer0::write_tmr0h(uint16_t, uint8_t, uint8_t new_value) { tmr0h_buffer_ = new_value; }

void Timer0::write_tmr0l(uint16_t, uint8_t, uint8_t new_value) {
    uint64_t now = core_.now();
    advance(now);
    uint8_t high = eight_bit() ? static_cast<uint8_t>(counter_ >> 8) : tmr0h_buffer_;
    counter_ = static_cast<uint16_t>((high << 8) | new_value);
    prescaler_.clear();
    inhibit_until_ = now + kWriteInhibit;
    reschedule();
}

// Before a T0CON write: the count up to now runs under the old setting.
uint8_t Timer0::catch_up(uint16_t, uint8_t, uint8_t new_value) {
    advance(core_.now());
    return new_value;
}

// Then on the new one; the prescaler keeps its count, wrapped to the new
// ratio (decisions R2).
void Timer0::write_t0con(uint16_t, uint8_t, uint8_t) {
    prescaler_.set_ratio(prescale());
    reschedule();
}

} // namespace pic18
