// Where the host's time goes, by area (the benchmark's split): a thread
// always charges one area, and a Scope switches it for its lifetime.
// Scopes sit where control crosses between areas: the firmware calling the
// runtime, an event handler, an interrupt routine, the plant's models, the
// bus.  Off by default, when a Scope costs a test of one flag; on, two reads
// of the time-stamp counter.  Counts are per thread and summed by totals().
#pragma once

#include <array>
#include <chrono>
#include <cstdint>

namespace pic18::host_time {

// The host's time in ticks of the time-stamp counter (of steady_clock where
// there is none): a few cycles to read, comparable between threads.
inline uint64_t stamp() {
#if defined(__x86_64__) || defined(__i386__)
    return __builtin_ia32_rdtsc(); // the builtin: no intrinsics header in every file that times
#else
    return static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

// Wait: a thread waiting for the others at the end of a window (--threads).
enum class Area : uint8_t { Other, Firmware, Core, Peripherals, Plant, Bus, Wait, Count };
inline constexpr std::size_t kAreas = static_cast<std::size_t>(Area::Count);
const char *name(Area a);

// Turns the accounting on (clearing the counts) or off (keeping them) for
// every thread.  Call it while no simulation runs.
void enable(bool on);
extern bool g_enabled;
inline bool enabled() { return g_enabled; }

struct Seconds {
    std::array<double, kAreas> by_area{};
    double total() const;
};
// The counts of every thread that charged time since enable(true), in
// seconds (the rate of the time-stamp counter measured until now).
Seconds totals();

// Never inlined: a fiber that yields inside a Scope may resume on another
// thread (System's blocks move), and each call must find that thread's counts.
[[gnu::noinline]] void switch_to(Area a, Area *previous);
[[gnu::noinline]] void switch_back(Area previous);

class Scope {
public:
    explicit Scope(Area a) {
        if (enabled())
            active_ = true, switch_to(a, &previous_);
    }
    // For the runtime's entry points, which only the firmware calls: on the
    // way out the firmware is charged again, whatever ran before it.
    Scope(Area a, Area back) {
        if (enabled())
            active_ = true, switch_to(a, &previous_), previous_ = back;
    }
    ~Scope() {
        if (active_)
            switch_back(previous_);
    }
    Scope(const Scope &) = delete;
    Scope &operator=(const Scope &) = delete;

private:
    bool active_ = false;
    Area previous_ = Area::Other;
};

// f() charged to `a` (then to `back`, or to what ran before): for the
// hottest borders, where even a Scope's bookkeeping shows when the
// accounting is off; then this is one test of a flag.
template <class F> decltype(auto) charged(Area a, F &&f) {
    if (!enabled()) [[likely]]
        return f();
    Scope s(a);
    return f();
}
template <class F> decltype(auto) charged(Area a, Area back, F &&f) {
    if (!enabled()) [[likely]]
        return f();
    Scope s(a, back);
    return f();
}

} // namespace pic18::host_time
