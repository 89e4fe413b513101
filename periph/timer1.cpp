#include "periph/timer1.h"

#include "pic18/sfr_map.h"

namespace pic18 {

namespace b = pic18::bits;

Timer1::Timer1(Core &core, SfrBus &bus, InterruptController &irq, Pin &t1cki, Pin &t1osi)
    : core_(core), bus_(bus), irq_(irq), overflow_(this, &Timer1::on_overflow) {
    // T1CON bit 6 is unimplemented on the FXX8.  With RD16=0 TMR1H is the
    // moving high byte, so it is not stable either.
    bus_.define(this, {
                          {.addr = sfr::T1CON,
                           .reset = 0x00,
                           .bits = rw(0xBF),
                           .write = wr<&Timer1::write_t1con>,
                           .pre_write = pre<&Timer1::catch_up>},
                          {sfr::TMR1L, 0x00, rw(0xFF), rd<&Timer1::read_tmr1l>, wr<&Timer1::write_tmr1l>, false},
                          {sfr::TMR1H, 0x00, rw(0xFF), rd<&Timer1::read_tmr1h>, wr<&Timer1::write_tmr1h>, false},
                      });
    t1cki.listen([this](uint64_t cycle, bool level) { on_edge(cycle, level, false); });
    t1osi.listen([this](uint64_t cycle, bool level) { on_edge(cycle, level, true); });
}

bool Timer1::on() const { return bus_.bit(sfr::T1CON, b::T1CON::TMR1ON); }
bool Timer1::external() const { return bus_.bit(sfr::T1CON, b::T1CON::TMR1CS); }
bool Timer1::rd16() const { return bus_.bit(sfr::T1CON, b::T1CON::RD16); }

uint32_t Timer1::prescale() const { return 1u << ((bus_.get(sfr::T1CON) >> b::T1CON::T1CKPS) & 0x03); }

void Timer1::advance(uint64_t to) {
    if (to <= base_)
        return;
    if (on() && !external())
        add_clocks(to - base_);
    base_ = to;
}

void Timer1::add_clocks(uint64_t clocks) { counter_ = static_cast<uint16_t>(counter_ + prescaler_.count(clocks)); }

uint16_t Timer1::count() {
    advance(core_.now());
    return counter_;
}

// Internal clock: the overflow falls where the increments still missing to
// 10000h have all been counted.
void Timer1::reschedule() {
    if (!on() || external()) {
        core_.cancel(overflow_);
        return;
    }
    uint64_t increments = 0x10000u - counter_;
    core_.schedule(overflow_, base_ + prescaler_.clocks_to(increments));
}

void Timer1::on_overflow(void *self, uint64_t when) {
    auto *t = static_cast<Timer1 *>(self);
    t->advance(when);
    t->irq_.raise(Irq::TMR1);
    t->reschedule();
}

// External clock: rising edges of T1OSI when the oscillator is enabled, of
// T1CKI otherwise.  Synchronised or not (T1SYNC), an edge counts at its own
// cycle (docs/decisions.md).
void Timer1::on_edge(uint64_t cycle, bool level, bool from_t1osi) {
    bool osc = bus_.bit(sfr::T1CON, b::T1CON::T1OSCEN);
    if (!level || !on() || !external() || from_t1osi != osc)
        return;
    advance(cycle);
    uint16_t before = counter_;
    add_clocks(1);
    if (counter_ == 0 && before == 0xFFFF)
        irq_.raise(Irq::TMR1);
}

uint8_t Timer1::read_tmr1l(uint16_t) {
    advance(core_.now());
    if (rd16())
        tmr1h_buffer_ = static_cast<uint8_t>(counter_ >> 8);
    return static_cast<uint8_t>(counter_);
}

uint8_t Timer1::read_tmr1h(uint16_t) {
    if (rd16())
        return tmr1h_buffer_;
    advance(core_.now());
    return static_cast<uint8_t>(counter_ >> 8);
}

// Any write into the counter (brought up to now by the caller) clears the
// prescaler; in RD16 mode a TMR1H write only fills the buffer and leaves the
// prescaler alone.
void Timer1::load(uint16_t value) {
    counter_ = value;
    prescaler_.clear();
    reschedule();
}

void Timer1::write_tmr1l(uint16_t, uint8_t, uint8_t new_value) {
    advance(core_.now());
    uint8_t high = rd16() ? tmr1h_buffer_ : static_cast<uint8_t>(counter_ >> 8);
    load(static_cast<uint16_t>(high << 8 | new_value));
}

void Timer1::write_tmr1h(uint16_t, uint8_t, uint8_t new_value) {
    if (rd16()) {
        tmr1h_buffer_ = new_value;
        return;
    }
    advance(core_.now());
    load(static_cast<uint16_t>(new_value << 8 | (counter_ & 0xFF)));
}

// Before a T1CON write: the count up to now runs under the old setting.
uint8_t Timer1::catch_up(uint16_t, uint8_t, uint8_t new_value) {
    advance(core_.now());
    return new_value;
}

// Then on the new one; the prescaler keeps its count wrapped to the new
// ratio, as Timer0's does (decisions R6).
void Timer1::write_t1con(uint16_t, uint8_t, uint8_t) {
    prescaler_.set_ratio(prescale());
    reschedule();
}

} // namespace pic18
