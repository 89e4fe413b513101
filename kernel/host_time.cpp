#include "kernel/host_time.h"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <numeric>
#include <vector>

namespace pic18::host_time {

bool g_enabled = false;

namespace {

struct Ticks {
    std::array<uint64_t, kAreas> by_area{};
    std::array<uint64_t, kAreas> intervals{}; // the switches that ended an interval of the area
};

// One per thread that charged time; a thread that ends leaves its counts
// in `retired`.
struct Registry {
    std::mutex lock;
    std::vector<Ticks *> live;
    Ticks retired;
    uint64_t since_stamp = 0;
    double switch_ticks = 0; // what one switch costs, charged to the interval it ends
    std::chrono::steady_clock::time_point since_clock;
};
Registry &registry() {
    static Registry r;
    return r;
}

struct ThreadCounts {
    Ticks ticks;
    Area current = Area::Other;
    uint64_t last = 0;
    ThreadCounts() {
        std::lock_guard g(registry().lock);
        registry().live.push_back(&ticks);
    }
    ~ThreadCounts() {
        Registry &r = registry();
        std::lock_guard g(r.lock);
        for (std::size_t a = 0; a < kAreas; ++a) {
            r.retired.by_area[a] += ticks.by_area[a];
            r.retired.intervals[a] += ticks.intervals[a];
        }
        std::erase(r.live, &ticks);
    }
    void charge(uint64_t now) {
        if (last) {
            ticks.by_area[static_cast<std::size_t>(current)] += now - last;
            ++ticks.intervals[static_cast<std::size_t>(current)];
        }
        last = now;
    }
};
thread_local ThreadCounts t_counts;

} // namespace

const char *name(Area a) {
    static constexpr const char *kNames[] = {"other", "firmware", "core", "peripherals", "plant", "bus", "wait"};
    return kNames[static_cast<std::size_t>(a)];
}

// The cost of the accounting itself: switches in a loop with nothing between.
double measure_switch_ticks() {
    constexpr int kPairs = 20000;
    Area previous = Area::Other;
    uint64_t t0 = stamp();
    for (int i = 0; i < kPairs; ++i) {
        switch_to(Area::Core, &previous);
        switch_back(previous);
    }
    return static_cast<double>(stamp() - t0) / (2 * kPairs);
}

void enable(bool on) {
    if (!on) {
        if (g_enabled)
            t_counts.charge(stamp()); // this thread's open interval
        t_counts.last = 0;
        g_enabled = false;
        return;
    }
    t_counts.last = 0; // this thread's counts exist before the lock is taken
    double cost = measure_switch_ticks();
    t_counts.ticks = {};
    t_counts.last = 0;
    Registry &r = registry();
    std::lock_guard g(r.lock);
    for (Ticks *t : r.live)
        *t = {};
    r.retired = {};
    r.switch_ticks = cost;
    r.since_stamp = stamp();
    r.since_clock = std::chrono::steady_clock::now();
    g_enabled = true;
}

void switch_to(Area a, Area *previous) {
    t_counts.charge(stamp());
    *previous = t_counts.current;
    t_counts.current = a;
}

void switch_back(Area previous) {
    t_counts.charge(stamp());
    t_counts.current = previous;
}

double Seconds::total() const { return std::accumulate(by_area.begin(), by_area.end(), 0.0); }

// Counter ticks become seconds at the rate they ran since enable(), less
// the accounting's own cost: one switch for each interval counted.
Seconds totals() {
    Registry &r = registry();
    std::lock_guard g(r.lock);
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.since_clock).count();
    double per_second = wall > 0 ? static_cast<double>(stamp() - r.since_stamp) / wall : 1;
    Seconds s;
    for (std::size_t a = 0; a < kAreas; ++a) {
        uint64_t n = r.retired.by_area[a], intervals = r.retired.intervals[a];
        for (const Ticks *t : r.live)
            n += t->by_area[a], intervals += t->intervals[a];
        double ticks = std::max(0.0, static_cast<double>(n) - static_cast<double>(intervals) * r.switch_ticks);
        s.by_area[a] = per_second > 0 ? ticks / per_second : 0;
    }
    return s;
}

} // namespace pic18::host_time
