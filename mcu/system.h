// Several MCUs sharing one timeline.  They run in lock-step windows no longer
// than the shortest latency between them; inside a window each MCU runs free
// up to its own events.  The order of MCUs inside a window is fixed, so runs
// are deterministic whatever the host does.
#pragma once

#include "can/bus.h"
#include "mcu/block_balance.h"
#include "mcu/mcu.h"
#include "mcu/window_threads.h"

#include <exception>
#include <memory>
#include <optional>
#include <vector>

namespace pic18 {

class System {
public:
    // Default window: 1 ms at 40 MHz.  Nothing couples MCUs yet; links that
    // do (CAN, USART) shorten it to their latency.
    static constexpr uint64_t kDefaultWindow = 10000;

    Mcu &add(McuConfig config, std::shared_ptr<const FirmwareImage> firmware);
    // An MCU running a real .hex on the instruction-set core.
    Mcu &add_program(McuConfig config, std::shared_ptr<const isa::Program> program);
    std::vector<std::unique_ptr<Mcu>> &mcus() { return mcus_; }
    ~System();

    // The MCUs of each window split over `n` host threads in blocks of
    // consecutive MCUs (at most one thread per MCU); 1: all on the caller's.
    // The blocks then follow the host time they take (decisions J2).
    // Outputs are the same for every n (decisions J1).  Call after the
    // MCUs are added.
    void set_threads(unsigned n);
    unsigned threads() const { return threads_ ? threads_->threads() : 1; }
    // Block b: MCUs [block_begins()[b], block_begins()[b + 1]).
    const std::vector<std::size_t> &block_begins();
    // Moves MCUs between the threads at once, as the balance does (tests).
    void set_block_begins(std::vector<std::size_t> begins);
    // The default for --threads: the host's cores, at least 1.
    static unsigned default_threads();
    void set_window(uint64_t cycles) { window_ = cycles; }
    uint64_t now() const { return now_; }
    // Lock-step windows run so far (the benchmark's counters): all, and
    // those the calling thread ran alone although it had others (J2).
    uint64_t windows() const { return windows_; }
    uint64_t windows_alone() const { return windows_alone_; }

    // One CAN bus of `bit_ns` per bit joining the CAN modules of every MCU
    // added so far (node n = the n-th MCU).  Windows then end at the bus's
    // events and last no longer than its shortest frame latency (at the
    // fastest node's bit time, read each window).
    can::Bus &enable_can(uint64_t bit_ns);
    can::Bus *can_bus() { return can_.get(); }

    // Run every MCU to `cycle` (all MCUs share one Fosc).  When a firmware
    // faults, the other MCUs finish the window they are in, now() becomes
    // the fault's cycle and the FirmwareFault is rethrown (the earliest, if
    // several MCUs faulted in the window; decisions E3).
    void run_until(uint64_t cycle);

private:
    // What one block of MCUs did in a window: the earliest fault, or an error
    // that is not the firmware's, and the earliest MCU's cycle at its end
    // (read while the block's MCUs are in its thread's cache).
    struct alignas(64) BlockResult {
        std::optional<FirmwareFault> fault;
        std::exception_ptr error;
        uint64_t earliest = kNever;
        uint64_t start = 0, finish = 0; // host ticks, in measured windows
    };
    uint64_t window_end(uint64_t cycle);
    void run_block(std::size_t block, uint64_t end);
    void run_window(uint64_t end);
    void balance_blocks(uint64_t done);

    std::vector<std::unique_ptr<Mcu>> mcus_;
    std::optional<BlockBalance> balance_;
    std::vector<BlockResult> results_;
    uint64_t window_cycle_ = 0; // the end of the window being run
    bool measure_ = false;      // this window's blocks note their host times
    uint64_t window_start_ = 0; // host ticks, in measured windows
    std::vector<uint64_t> finish_, busy_;
    std::unique_ptr<WindowThreads> threads_;
    std::unique_ptr<can::Bus> can_;
    uint64_t window_ = kDefaultWindow;
    uint64_t now_ = 0;
    uint64_t windows_ = 0;
    uint64_t windows_alone_ = 0;
};

} // namespace pic18
