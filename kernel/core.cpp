#include "kernel/core.h"
#include "kernel/host_time.h"

#include <algorithm>

namespace pic18 {

// The armed events are kept sorted latest first, so that the earliest -
// the horizon's, and the next to fire - is the last one.  Ties at a cycle
// fire in arming order: a new event goes before every one due at or before
// its cycle.  Most are armed for soon (a timer's next period), so its place
// is sought from the back.
void Core::schedule(Event &e, uint64_t at) {
    if (e.armed())
        unlink(e);
    e.when_ = at;
    armed_.push_back(&e);
    auto place = armed_.end() - 1;
    for (; place != armed_.begin() && place[-1]->when_ <= at; --place)
        *place = place[-1];
    *place = &e;
    earliest_ = armed_.back()->when_;
    update_horizon();
}

void Core::cancel(Event &e) {
    if (!e.armed())
        return;
    unlink(e);
    update_horizon();
}

// Takes an armed event out of the queue and disarms it.
void Core::unlink(Event &e) {
    auto place = armed_.end() - 1;
    while (*place != &e)
        --place;
    for (; place + 1 != armed_.end(); ++place)
        *place = place[1];
    armed_.pop_back();
    e.when_ = kNever;
    earliest_ = armed_.empty() ? kNever : armed_.back()->when_;
}

void Core::request_attention(uint64_t at) {
    attention_ = std::min(attention_, at);
    update_horizon();
}

void Core::set_window_end(uint64_t cycle) {
    window_end_ = cycle;
    update_horizon();
}

void Core::end_window_now() {
    if (yield_fn_)
        set_window_end(clock_->cycles);
}

// The segment the firmware just charged ends at cycles; the due point lies
// inside it.  Time goes back to the due point, what is due happens (an ISR
// runs there, at its exact cycle), then the rest of the segment is charged.
void Core::sync() {
    while (clock_->cycles >= clock_->horizon) {
        uint64_t due = clock_->horizon;
        uint64_t outer = std::exchange(deferred_, clock_->cycles - due);
        clock_->cycles = due;
        step();
        clock_->cycles += std::exchange(deferred_, outer);
    }
}

void Core::step() {
    pass_due_point();
    if (irq_)
        irq_->poll();
}

void Core::pass_due_point() {
    fire_due();
    if (attention_ <= clock_->cycles)
        attention_ = kNever;
    if (clock_->cycles >= window_end_ && yield_fn_) {
        update_horizon();
        yield_fn_(yield_ctx_);
    }
    update_horizon();
}

// Events due by now fire in time order, ties in arming order; a handler may
// re-arm its own or other events.  No firmware runs before the callers
// update the horizon, so taking an event out leaves it as it is.
void Core::fire_due() {
    while (earliest_ <= clock_->cycles) {
        Event *first = armed_.back();
        uint64_t when = first->when_;
        unlink(*first);
        host_time::charged(host_time::Area::Peripherals, [first, when] { first->handler_(first->owner_, when); });
    }
}

void Core::idle_until(uint64_t cycle) {
    while (clock_->horizon <= cycle) {
        clock_->cycles = std::max(clock_->cycles, clock_->horizon);
        step();
    }
    clock_->cycles = std::max(clock_->cycles, cycle);
}

uint64_t Core::skip_iterations(uint32_t iter_cost) {
    uint64_t skip = whole_iterations(clock_->cycles, clock_->horizon, iter_cost);
    clock_->cycles += skip;
    return skip;
}

bool Core::run_asleep(bool (*awake)(void *), void *ctx, uint64_t until) {
    while (!(awake && awake(ctx))) {
        uint64_t due = std::max(clock_->cycles, clock_->horizon);
        if (due >= until) {
            if (until == kNever)
                return false;
            clock_->cycles = std::max(clock_->cycles, until);
            return true;
        }
        clock_->cycles = due;
        pass_due_point();
    }
    return true;
}

} // namespace pic18
