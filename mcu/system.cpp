#include "mcu/system.h"
#include "kernel/host_time.h"

#include <algorithm>
#include <utility>

namespace pic18 {

System::~System() = default;

Mcu &System::add(McuConfig config, std::shared_ptr<const FirmwareImage> firmware) {
    if (threads_)
        throw SimError("add the MCUs before choosing the threads");
    balance_.reset();
    if (!mcus_.empty() && config.fosc_hz != mcus_.front()->config().fosc_hz)
        throw SimError("all MCUs of one system run at the same Fosc");
    mcus_.push_back(std::make_unique<Mcu>(std::move(config), std::move(firmware)));
    return *mcus_.back();
}

Mcu &System::add_program(McuConfig config, std::shared_ptr<const isa::Program> program) {
    if (!mcus_.empty() && config.fosc_hz != mcus_.front()->config().fosc_hz)
        throw SimError("all MCUs of one system run at the same Fosc");
    mcus_.push_back(std::make_unique<Mcu>(std::move(config), std::move(program)));
    return *mcus_.back();
}

can::Bus &System::enable_can(uint64_t bit_ns) {
    if (can_)
        throw SimError("the system has a CAN bus already");
    if (mcus_.empty())
        throw SimError("add the MCUs before their CAN bus");
    can_ = std::make_unique<can::Bus>(bit_ns);
    for (auto &m : mcus_)
        m->can().attach(*can_);
    return *can_;
}

// The bus is caught up to now_; the window ends no later than its next
// event (a decision, a callback to a controller without an inbox), so the
// bus finds every MCU at its cycle there (an MCU that ran ahead to the end
// of an earlier window waits there), and no MCU has passed a report it
// posts to a CAN module (decisions C23).
uint64_t System::window_end(uint64_t cycle) {
    uint64_t end = std::min(cycle, now_ + window_);
    if (!can_)
        return end;
    // Read each window: a node leaving configuration mode may take a shorter bit.
    uint64_t latency = can_->min_frame_latency_ns() * 1000 / mcus_.front()->tcy_ps();
    end = std::min(end, now_ + std::max<uint64_t>(1, latency));
    if (can_->next_event_time() == can::kForever)
        return end;
    return std::min(end, std::max(now_ + 1, mcus_.front()->can().to_cycle(can_->next_event_time())));
}

unsigned System::default_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

void System::set_threads(unsigned n) {
    if (n == 0)
        throw SimError("the number of threads is at least 1");
    threads_.reset();
    auto blocks = static_cast<std::size_t>(std::clamp<std::size_t>(n, 1, std::max<std::size_t>(1, mcus_.size())));
    balance_.emplace(mcus_.size(), blocks);
    results_.assign(blocks, {});
    finish_.assign(blocks, 0);
    busy_.assign(blocks, 0);
    if (blocks > 1)
        threads_ = std::make_unique<WindowThreads>(static_cast<unsigned>(blocks),
                                                   [this](std::size_t b) { run_block(b, window_cycle_); });
}

// A fault stops only its MCU: the others finish the window, so the work of a
// window is the same in one block or several (decisions E3, J2).
void System::run_block(std::size_t block, uint64_t end) {
    BlockResult &r = results_[block];
    if (r.fault || r.error)
        r = {};
    r.earliest = kNever;
    if (measure_)
        r.start = host_time::stamp();
    const std::vector<std::size_t> &begins = balance_->begins();
    try {
        for (std::size_t i = begins[block]; i < begins[block + 1]; ++i) {
            try {
                mcus_[i]->run_until(end);
            } catch (const FirmwareFault &f) {
                if (!r.fault || f.cycle < r.fault->cycle)
                    r.fault = f;
            }
            r.earliest = std::min(r.earliest, mcus_[i]->now());
        }
    } catch (...) {
        r.error = std::current_exception();
    }
    if (measure_)
        r.finish = host_time::stamp();
}

// One window in eight is measured: a time stamp costs some tens of cycles.
void System::run_window(uint64_t end) {
    if (!balance_)
        set_threads(1);
    window_cycle_ = end;
    measure_ = threads_ && windows_ % 8 == 0;
    if (measure_)
        window_start_ = host_time::stamp();
    if (threads_ && !balance_->alone()) {
        threads_->run_window();
    } else {
        windows_alone_ += threads_ != nullptr;
        for (std::size_t b = 0; b < results_.size(); ++b)
            run_block(b, end);
    }
    if (measure_)
        balance_blocks(host_time::stamp());
    // The earliest fault is the run's, the first MCU's of those at one cycle.
    const FirmwareFault *first = nullptr;
    for (BlockResult &r : results_) {
        if (r.error)
            std::rethrow_exception(std::exchange(r.error, nullptr));
        if (r.fault && (!first || r.fault->cycle < first->cycle))
            first = &*r.fault;
    }
    if (first) {
        now_ = std::max(now_, first->cycle);
        throw *first;
    }
}

// Time stamps of two threads may disagree by a little: a finish read
// before the window's start counts as at it.
void System::balance_blocks(uint64_t done) {
    for (std::size_t b = 0; b < results_.size(); ++b) {
        const BlockResult &r = results_[b];
        finish_[b] = r.finish > window_start_ ? r.finish - window_start_ : 0;
        busy_[b] = r.finish > r.start ? r.finish - r.start : 0;
    }
    balance_->add(finish_, busy_, done - window_start_);
}

const std::vector<std::size_t> &System::block_begins() {
    if (!balance_)
        set_threads(1);
    return balance_->begins();
}

void System::set_block_begins(std::vector<std::size_t> begins) {
    if (!balance_)
        set_threads(1);
    balance_->set_begins(std::move(begins));
}

void System::run_until(uint64_t cycle) {
    while (now_ < cycle) {
        uint64_t end = window_end(cycle);
        ++windows_;
        run_window(end);
        now_ = end;
        if (!can_)
            continue;
        // An MCU stops early at a CAN request; the bus catches up to the
        // earliest MCU, and the next window starts there.
        for (const BlockResult &r : results_)
            now_ = std::min(now_, r.earliest);
        host_time::Scope bus(host_time::Area::Bus);
        can_->advance_to(mcus_.front()->can().to_ns(now_));
    }
}

} // namespace pic18
