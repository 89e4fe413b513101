// Where the MCUs of a System split into blocks, one block per host thread
// (decisions J2).  Blocks are contiguous.  They start balanced by count;
// then the host time each block takes is measured in some windows, and
// after every epoch of such windows the block done last gives one MCU, from
// its end nearer the faster of its neighbours, to that neighbour, if the
// two differ by more than 1.5 of the slowest block's MCUs.  When the
// windows hold too little work to pay for handing it to other threads, the
// calling thread runs every block alone: each epoch in one way is followed
// by one the other way now and then, and the way whose windows took less
// host time is kept for the next kStay.  Which thread runs an MCU changes
// nothing in its results (J1), so this only moves work.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pic18 {

class BlockBalance {
public:
    static constexpr unsigned kEpoch = 1024; // measured windows
    static constexpr unsigned kStay = 15;    // epochs kept in the faster way before the other is tried again

    BlockBalance(std::size_t mcus, std::size_t blocks);

    // Block b: MCUs [begins()[b], begins()[b + 1]).
    const std::vector<std::size_t> &begins() const { return begins_; }
    // Another split of the same MCUs into as many blocks, none empty.
    void set_begins(std::vector<std::size_t> begins);
    std::size_t blocks() const { return begins_.size() - 1; }
    // The calling thread runs every block of the next windows.
    bool alone() const { return alone_; }

    // One measured window, in host ticks from its start: for each block,
    // when it finished and how long it ran, and when the calling thread,
    // which runs block 0, saw them all done.  A block of another thread is
    // done for the caller later than it finished: by the time its finish
    // takes to be seen, measured in the windows that waited for it.  True
    // when the epoch ended and a boundary moved.
    bool add(const std::vector<uint64_t> &finish, const std::vector<uint64_t> &busy, uint64_t seen_done);

private:
    bool rebalance();
    void choose_way(double mean_window);

    std::vector<std::size_t> begins_;
    std::vector<uint64_t> finish_, busy_; // sums over the epoch
    uint64_t seen_late_ = 0;              // sum of the waits for the last worker's finish to be seen
    unsigned waited_ = 0;                 // the windows of that sum
    uint64_t window_sum_ = 0;             // sum of seen_done
    unsigned windows_ = 0;
    bool alone_ = false, trying_ = false;      // trying: this epoch is the other way's trial
    double mean_threads_ = 0, mean_alone_ = 0; // host ticks a window in each way's last epoch
    unsigned stay_ = 0;                        // epochs before the next trial
};

} // namespace pic18
