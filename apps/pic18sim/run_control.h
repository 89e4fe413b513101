// What every app's run loop shares: SIGINT/SIGTERM ending a run at the next
// boundary, a paced sleep a signal cuts short, and the firmware-fault lines.
#pragma once

#include "mcu/system.h"

#include <chrono>

namespace pic18 {

// From now on SIGINT and SIGTERM set stop_requested() instead of killing.
void stop_on_signals();
bool stop_requested();

// Sleeps in steps of at most 50 ms, so that a signal stops even a run paced
// a billion times slower than real time at once.
void sleep_until_or_stopped(std::chrono::steady_clock::time_point when);

// One stderr line "PROG: mcuN: firmware fault at cycle C: ..." per MCU that
// faulted (stdout flushed first, so the lines follow what was printed);
// true if any did.
bool report_faults(const char *prog, System &sys);

} // namespace pic18
