#include "periph/timer2.h"

#include "pic18/sfr_map.h"

namespace pic18 {

namespace b = pic18::bits;

Timer2::Timer2(Core &core, SfrBus &bus, InterruptController &irq)
    : core_(core), bus_(bus), irq_(irq), flag_(this, &Timer2::on_postscaler) {
    bus_.define(this, {
                          {.addr = sfr::T2CON,
                           .reset = 0x00,
                           .bits = rw(0x7F),
                           .write = wr<&Timer2::write_t2con>,
                           .pre_write = pre<&Timer2::catch_up>},
                          {.addr = sfr::PR2,
                           .reset = 0xFF,
                           .bits = rw(0xFF),
                           .write = wr<&Timer2::write_pr2>,
                           .pre_write = pre<&Timer2::catch_up>},
                          {sfr::TMR2, 0x00, rw(0xFF), rd<&Timer2::read_tmr2>, wr<&Timer2::write_tmr2>, false},
                      });
}

bool Timer2::on() const { return bus_.bit(sfr::T2CON, b::T2CON::TMR2ON); }

uint32_t Timer2::prescale() const {
    static constexpr uint32_t kRatio[4] = {1, 4, 16, 16};
    return kRatio[(bus_.get(sfr::T2CON) >> b::T2CON::T2CKPS) & 0x03];
}

uint32_t Timer2::postscale() const { return ((bus_.get(sfr::T2CON) >> b::T2CON::TOUTPS) & 0x0F) + 1u; }

uint32_t Timer2::period() const { return bus_.get(sfr::PR2) + 1u; }

// From TMR2 to the increment that follows TMR2 == PR2.  A TMR2 above PR2
// (PR2 lowered under it) first counts up through FFh and wraps to 00h.
uint64_t Timer2::increments_to_match() const { return static_cast<uint8_t>(bus_.get(sfr::PR2) - counter_) + 1u; }

void Timer2::advance(uint64_t to) {
    if (to <= base_)
        return;
    if (on())
        add_increments(prescaler_.count(to - base_));
    base_ = to;
}

void Timer2::add_increments(uint64_t increments) {
    uint64_t first = increments_to_match();
    if (increments < first) {
        counter_ = static_cast<uint8_t>(counter_ + increments);
        return;
    }
    increments -= first;
    uint64_t matches = 1 + increments / period();
    counter_ = static_cast<uint8_t>(increments % period());
    postscaler_ = static_cast<uint32_t>((postscaler_ + matches) % postscale());
}

uint8_t Timer2::count() {
    advance(core_.now());
    return counter_;
}

// The flag falls at the match reset that completes the postscaler's count.
void Timer2::reschedule() {
    if (!on()) {
        core_.cancel(flag_);
        return;
    }
    uint64_t increments = increments_to_match() + uint64_t(postscale() - 1 - postscaler_) * period();
    core_.schedule(flag_, base_ + prescaler_.clocks_to(increments));
}

void Timer2::on_postscaler(void *self, uint64_t when) {
    auto *t = static_cast<Timer2 *>(self);
    t->advance(when);
    t->irq_.raise(Irq::TMR2);
    t->reschedule();
}

uint8_t Timer2::read_tmr2(uint16_t) { return count(); }

void Timer2::restart(uint8_t value) {
    counter_ = value;
    prescaler_.clear();
    postscaler_ = 0;
    reschedule();
}

void Timer2::write_tmr2(uint16_t, uint8_t, uint8_t new_value) {
    advance(core_.now());
    restart(new_value);
}

// Before a T2CON or PR2 write: the count up to now runs under the old
// setting and against the old period; the new ones apply from here.
uint8_t Timer2::catch_up(uint16_t, uint8_t, uint8_t new_value) {
    advance(core_.now());
    return new_value;
}

// The new prescale value; the write clears the prescaler and the
// postscaler (decisions R9).
void Timer2::write_t2con(uint16_t, uint8_t, uint8_t) {
    prescaler_.set_ratio(prescale());
    restart(counter_);
}

void Timer2::write_pr2(uint16_t, uint8_t, uint8_t) { reschedule(); }

} // namespace pic18
