#include "pic18sim/run_control.h"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

namespace pic18 {

namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

void request_stop(int) { g_stop_requested = 1; }

} // namespace

void stop_on_signals() {
    struct sigaction sa {};
    sa.sa_handler = request_stop;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return g_stop_requested != 0; }

void sleep_until_or_stopped(std::chrono::steady_clock::time_point when) {
    constexpr auto kStep = std::chrono::milliseconds(50);
    while (!stop_requested()) {
        auto now = std::chrono::steady_clock::now();
        if (now >= when)
            return;
        std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(when - now, kStep));
    }
}

bool report_faults(const char *prog, System &sys) {
    bool any = false;
    for (const auto &m : sys.mcus())
        if (const FirmwareFault *f = m->fault()) {
            std::fflush(stdout);
            std::cout.flush();
            std::cerr << prog << ": " << f->what() << std::endl;
            any = true;
        }
    return any;
}

} // namespace pic18
