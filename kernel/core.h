// The core of one MCU: its cycle counter, its event queue and the horizon at
// which running firmware must hand control back.  It knows nothing of timers,
// ports or CAN: peripherals schedule Events, and an InterruptHook is asked at
// every sync point whether to vector.
#pragma once

#include "pic18_abi.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace pic18 {

inline constexpr uint64_t kNever = std::numeric_limits<uint64_t>::max();

class Core;

// A happening a peripheral schedules at a cycle: an overflow, the end of a
// conversion.  Owned by the peripheral; at most one pending time per Event.
class Event {
public:
    using Handler = void (*)(void *owner, uint64_t when);
    Event(void *owner, Handler handler) : owner_(owner), handler_(handler) {}
    bool armed() const { return when_ != kNever; }
    uint64_t when() const { return when_; }

private:
    friend class Core;
    void *owner_;
    Handler handler_;
    uint64_t when_ = kNever;
};

// Consulted at each sync point; the MCU's interrupt controller implements it.
class InterruptHook {
public:
    virtual ~InterruptHook() = default;
    // Vector to an ISR now if one is due; returns true if an ISR ran.
    virtual bool poll() = 0;
};

class Core {
public:
    explicit Core(pic18_clock *clock) : clock_(clock) {}

    uint64_t now() const { return clock_->cycles; }
    uint64_t horizon() const { return clock_->horizon; }
    // Only for the scheduler and for tests without firmware.
    void set_now(uint64_t cycle) { clock_->cycles = cycle; }

    void schedule(Event &e, uint64_t at);
    void cancel(Event &e);
    // Ask for a sync point at `at` (e.g. an interrupt became due).
    void request_attention(uint64_t at);
    void set_interrupt_hook(InterruptHook *hook) { irq_ = hook; }

    // The firmware crossed the horizon: fire what is due, take interrupts,
    // yield at the window end.  Re-entrant (ISRs run nested inside it).
    void sync();
    // Inside sync: the cycles of the current segment past the due point,
    // which sync charges after what is due (an ISR) has run; the caller
    // takes them over and sync charges nothing (the instruction-set core,
    // whose interrupted instruction's cycles the interrupt entry absorbs).
    uint64_t take_deferred() { return std::exchange(deferred_, 0); }
    // The firmware handed control back at a window end inside sync: it stands
    // at now() + deferred().  For parking a spin loop (decisions J3).
    uint64_t deferred() const { return deferred_; }
    // The parked firmware as if it had run to `charged` and crossed the
    // horizon `due` <= charged there: time moves to `due` and what is due
    // there happens as sync makes it happen, but for the interrupt
    // controller's poll and the window's yield, which are the caller's.
    void pass_parked(uint64_t due, uint64_t charged) {
        clock_->cycles = due;
        deferred_ = charged - due;
        fire_due();
        if (attention_ <= due)
            attention_ = kNever;
        update_horizon();
    }
    // Advance to `cycle` with no firmware running (used when main returned
    // and by tests): every event on the way fires at its cycle.
    void idle_until(uint64_t cycle);
    // Skip whole iterations of a side-effect-free loop up to the next due
    // point; returns the Tcy skipped.  The caller guarantees now() < horizon.
    uint64_t skip_iterations(uint32_t iter_cost);
    // The Tcy of the whole iterations from `from` that end before `before`.
    static uint64_t whole_iterations(uint64_t from, uint64_t before, uint32_t iter_cost) {
        return (before - from - 1) / iter_cost * iter_cost;
    }
    // The CPU asleep (the instruction-set core's SLEEP): time runs from due
    // point to due point - events fire, windows end - and no interrupt is
    // taken, until awake(ctx) holds (checked at once and after each due
    // point) or `until` is reached.  Returns false, with time where it was,
    // if nothing is ever due: nothing could wake the CPU.
    bool run_asleep(bool (*awake)(void *), void *ctx, uint64_t until);

    void set_window_end(uint64_t cycle);
    // Ends the current window at now(): the running firmware hands control
    // back to the scheduler before its next instruction (a peripheral whose
    // request others must see at its cycle).  Nothing without a scheduler.
    void end_window_now();
    uint64_t window_end() const { return window_end_; }

    // A model found that the run must stop (its own fault() says why): the
    // MCU tests this one flag after each window instead of every model.
    void note_fault() { faulted_ = true; }
    bool faulted() const { return faulted_; }
    // Called when the window end is reached; the scheduler's fiber switch.
    void set_window_yield(void (*fn)(void *), void *ctx) { yield_fn_ = fn, yield_ctx_ = ctx; }

private:
    void step();
    void pass_due_point();
    void fire_due();
    void update_horizon() { clock_->horizon = std::min(std::min(attention_, window_end_), earliest_); }
    void unlink(Event &e);

    pic18_clock *clock_;
    std::vector<Event *> armed_; // latest first: the earliest is at the back
    uint64_t earliest_ = kNever; // armed_.back()'s cycle
    uint64_t attention_ = kNever;
    uint64_t deferred_ = 0; // the innermost sync's segment past its due point
    uint64_t window_end_ = kNever;
    bool faulted_ = false;
    InterruptHook *irq_ = nullptr;
    void (*yield_fn_)(void *) = nullptr;
    void *yield_ctx_ = nullptr;
};

} // namespace pic18
