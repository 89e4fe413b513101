// Inside a lock-step window the MCUs of a System run on several host threads
// (decisions J1), and each may retime its node or ask for a frame while the
// others do the same.  Built with ThreadSanitizer: any data race between two
// such calls fails the test (exit status 66), whether or not it changed a
// result this time.
#include "test_node.h"

#include <gtest/gtest.h>

#include <barrier>
#include <thread>

using namespace can_test;

namespace {

// Four nodes; the bus has run idle to 5 us, so every node's skip pends.
// Nodes 0 and 1 are retimed (a controller leaving configuration mode) and
// then ask for a frame, on `threads` threads at once; nodes 2 and 3 stay
// idle.  Returns every callback, in the bus's order.
std::vector<std::string> window_of_two_requests(int threads) {
    Bus bus(1000);
    TestNode n[4];
    std::vector<std::string> all;
    for (int i = 0; i < 4; ++i) {
        n[i].all = &all, n[i].tag = std::to_string(i);
        bus.attach(n[i], NodeConfig{1000, 875});
    }
    bus.advance_to(5000);
    auto mcu = [&](int i) {
        bus.retime(i, NodeTiming{1000, 700, 125}, 5200 + 100 * static_cast<uint64_t>(i));
        send(bus, i, n[i], frame(0x100 + static_cast<uint32_t>(i), {static_cast<uint8_t>(i)}), 6000);
    };
    if (threads == 1) {
        mcu(0);
        mcu(1);
    } else {
        std::barrier window(2);
        std::thread other([&] {
            window.arrive_and_wait();
            mcu(1);
        });
        window.arrive_and_wait();
        mcu(0);
        other.join();
    }
    bus.advance_to(1'000'000);
    return all;
}

} // namespace

TEST(CanBusThreads, NodesChangedFromTwoThreadsInOneWindowShareNothing) {
    std::vector<std::string> one = window_of_two_requests(1);
    // Both frames arrive, the lower ID first, each seen by the three others.
    ASSERT_EQ(std::count_if(one.begin(), one.end(), [](const std::string &s) { return s.find(" rx ") != s.npos; }), 6);
    for (int run = 0; run < 20; ++run)
        ASSERT_EQ(window_of_two_requests(2), one) << "run " << run;
}
