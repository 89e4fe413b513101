#include "mcu/block_balance.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace pic18 {

BlockBalance::BlockBalance(std::size_t mcus, std::size_t blocks) : finish_(blocks), busy_(blocks) {
    if (blocks == 0 || blocks > std::max<std::size_t>(1, mcus))
        throw std::invalid_argument("blocks of MCUs: between 1 and the number of MCUs");
    for (std::size_t b = 0; b <= blocks; ++b)
        begins_.push_back(b * mcus / blocks);
}

void BlockBalance::set_begins(std::vector<std::size_t> begins) {
    bool ok = begins.size() == begins_.size() && begins.front() == 0 && begins.back() == begins_.back();
    for (std::size_t b = 0; ok && b + 1 < begins.size(); ++b)
        ok = begins[b] < begins[b + 1];
    if (!ok)
        throw std::invalid_argument("blocks of MCUs: as many blocks, none empty, covering every MCU in order");
    begins_ = std::move(begins);
}

bool BlockBalance::add(const std::vector<uint64_t> &finish, const std::vector<uint64_t> &busy, uint64_t seen_done) {
    for (std::size_t b = 0; b < blocks(); ++b)
        finish_[b] += finish[b], busy_[b] += busy[b];
    uint64_t last_worker = blocks() > 1 ? *std::max_element(finish.begin() + 1, finish.end()) : 0;
    if (last_worker > finish[0] && seen_done > last_worker)
        seen_late_ += seen_done - last_worker, ++waited_;
    window_sum_ += seen_done;
    if (++windows_ < kEpoch)
        return false;
    bool moved = !alone_ && rebalance();
    choose_way(static_cast<double>(window_sum_) / windows_);
    std::fill(finish_.begin(), finish_.end(), 0);
    std::fill(busy_.begin(), busy_.end(), 0);
    seen_late_ = window_sum_ = 0;
    waited_ = windows_ = 0;
    return moved;
}

// After a trial the faster way stays for kStay epochs, then the other is
// tried again: the work in a window changes as the firmware does.
void BlockBalance::choose_way(double mean_window) {
    (alone_ ? mean_alone_ : mean_threads_) = mean_window;
    if (trying_) {
        alone_ = mean_alone_ < mean_threads_;
        trying_ = false;
        stay_ = kStay;
        return;
    }
    if (stay_ > 0 && --stay_ > 0)
        return;
    alone_ = !alone_;
    trying_ = true;
}

// Moving one MCU of mean cost c from the block s done last to its neighbour
// n brings the times they are done from F_s and F_n to about F_s - c and F_n + c:
// worth it when F_s - F_n > c; above 1.5 c, the move cannot be undone by the
// next epoch's (the difference left is under c/2 the other way).
bool BlockBalance::rebalance() {
    if (waited_)
        for (std::size_t b = 1; b < blocks(); ++b)
            finish_[b] += seen_late_ * windows_ / waited_;
    auto s = static_cast<std::size_t>(std::max_element(finish_.begin(), finish_.end()) - finish_.begin());
    std::size_t size = begins_[s + 1] - begins_[s];
    if (size < 2)
        return false;
    bool has_left = s > 0, has_right = s + 1 < blocks();
    if (!has_left && !has_right)
        return false;
    bool left = has_left && (!has_right || finish_[s - 1] <= finish_[s + 1]);
    std::size_t n = left ? s - 1 : s + 1;
    double c = static_cast<double>(busy_[s]) / static_cast<double>(size);
    if (static_cast<double>(finish_[s] - finish_[n]) <= 1.5 * c)
        return false;
    if (left)
        ++begins_[s];
    else
        --begins_[s + 1];
    return true;
}

} // namespace pic18
