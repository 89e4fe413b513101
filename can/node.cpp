#include "can/node.h"

#include <algorithm>

namespace can {

namespace {
constexpr bool kDominant = false, kRecessive = true;
constexpr int kFlagBits = 6, kDelimiterBits = 8, kSuspendBits = 8;
constexpr int kIdleRun = 11, kRecoveryRuns = 128;
} // namespace

void Node::begin_cell() {
    cell_start_ += bit_ns_;
    drive_ = next_drive_;
    sampled_ = false;
}

// Nodes between frames take the edge as SOF; so does a node about to send
// its own SOF, which then starts in step with the other transmitter.
bool Node::hard_syncs() const {
    return connected_ && (mode_ == Mode::Idle || mode_ == Mode::Intermission || mode_ == Mode::Suspend || starting());
}

void Node::hard_sync(uint64_t t) {
    cell_start_ = t;
    sampled_ = false;
    drive_ = next_drive_;
}

// An edge before the sample point comes late: the cell is lengthened.  One
// after it belongs to the next bit, which comes early: the cell is shortened,
// and if by the whole error the next cell begins at the edge.
void Node::resync(uint64_t t) {
    if (!sampled_) {
        cell_start_ += std::min(t - cell_start_, sjw_ns_);
        return;
    }
    uint64_t shorten = std::min(cell_end() - t, sjw_ns_);
    cell_start_ -= shorten;
    if (cell_end() == t)
        begin_cell();
}

// Back on the wire a node waits for bus idle (integrates); a bus-off node
// stays bus-off, its recovery count going on (rule 12: only 128 x 11
// recessive bits end it).
void Node::reconnect() {
    connected_ = true;
    transmitting_ = false;
    drive_ = next_drive_ = kRecessive;
    if (mode_ == Mode::BusOff)
        return;
    mode_ = Mode::Integrating;
    recessive_run_ = 0;
}

// The grid of bit cells is kept: the new timing starts with the first cell
// at or after `t`.  A node caught inside traffic lost the frame's bit
// positions with its old clock, so it waits for bus idle (integrates).
void Node::retime(uint64_t bit_ns, uint64_t sample_ns, uint64_t sjw_ns, uint64_t t) {
    uint64_t start = sampled_ ? cell_end() : cell_start_;
    if (start < t)
        start += (t - start + bit_ns_ - 1) / bit_ns_ * bit_ns_;
    bit_ns_ = bit_ns, sample_ns_ = sample_ns, sjw_ns_ = sjw_ns;
    cell_start_ = start;
    sampled_ = false;
    drive_ = next_drive_ = kRecessive;
    if (in_traffic()) {
        mode_ = Mode::Integrating;
        transmitting_ = false;
        recessive_run_ = 0;
    }
}

// Requests for times still to come, made while an earlier one is pending,
// are kept in later_: asked at wake_at_, the controller may have nothing due
// (its next frame is for later) and must be asked again at each of them.
void Node::request(uint64_t t) {
    if (wants_ && t > wake_at_) {
        if (t > sample_time())
            later_.insert(t);
        return;
    }
    if (wants_ && wake_at_ > sample_time())
        later_.insert(wake_at_);
    wake_at_ = t;
    wants_ = true;
}

// Every counter change is published; a state change also tells the controller.
void Node::publish(NodeHost &host, bool state_changed) {
    Report r{cell_end(), id_, state_changed ? Report::Kind::State : Report::Kind::Counters};
    r.counters = ec_.counters();
    host.report(r);
}

void Node::sample(bool level, NodeHost &host) {
    sampled_ = true;
    next_drive_ = kRecessive;
    switch (mode_) {
    case Mode::Frame: frame_bit(level, host); break;
    case Mode::ErrorFlag: flag_bit(level, host); break;
    case Mode::ErrorDelim: delimiter_bit(level, host); break;
    case Mode::BusOff: bus_off_bit(level, host); break;
    case Mode::Integrating:
        recessive_run_ = level ? recessive_run_ + 1 : 0;
        if (recessive_run_ == kIdleRun) {
            mode_ = Mode::Idle;
            try_start(host);
        }
        break;
    case Mode::Intermission:
    case Mode::Suspend:
    case Mode::Idle:
        if (level == kDominant)
            start_receiving(level, host);
        else
            end_of_frame_space(host);
        break;
    }
}

// Intermission (3 bits), then for an error-passive node that transmitted the
// suspend-transmission field (8 bits), then idle.  A dominant bit in any of
// them is taken as SOF (overload frames are not modelled).
void Node::end_of_frame_space(NodeHost &host) {
    count_space_bit();
    if (mode_ == Mode::Idle)
        try_start(host);
}

void Node::try_start(NodeHost &host) {
    if (!wants_at(sample_time()))
        return;
    std::optional<Frame> f = host.offer(id_, sample_time(), tx_babble_);
    later_.erase(later_.begin(), later_.upper_bound(sample_time())); // this ask answers them
    if (!f) {
        // Nothing due now; frames announced for later keep the node waking.
        wants_ = !later_.empty();
        if (wants_) {
            wake_at_ = *later_.begin();
            later_.erase(later_.begin());
        }
        return;
    }
    tx_frame_ = *f;
    tx_ = frame_bits(*f);
    tx_pos_ = 0;
    transmitting_ = role_tx_ = true;
    mode_ = Mode::Frame;
    next_drive_ = kDominant; // SOF
}

void Node::start_receiving(bool sof_level, NodeHost &host) {
    mode_ = Mode::Frame;
    transmitting_ = role_tx_ = false;
    space_bits_ = 0;
    dec_.start();
    sof_ = cell_start_;
    decoded(dec_.push(sof_level), host);
}

void Node::frame_bit(bool level, NodeHost &host) {
    if (transmitting_) {
        if (tx_pos_ == 0) {
            dec_.start();
            sof_ = cell_start_;
        }
        if (!transmitter_check(level, host))
            return;
    }
    decoded(dec_.push(level), host);
    if (transmitting_ && mode_ == Mode::Frame && tx_pos_ < tx_.size())
        next_drive_ = tx_[tx_pos_].level;
}

// Compares what the node sent with what it reads; false if it stopped being
// the transmitter of an unbroken frame (an error; after a lost arbitration it
// goes on as a receiver and true is returned).
bool Node::transmitter_check(bool level, NodeHost &host) {
    const Bit sent = tx_[tx_pos_++];
    if (sent.level == level) {
        if (sent.field == Field::AckSlot) { // nobody acknowledged
            error(ErrorType::Ack, host);
            return false;
        }
        return true;
    }
    if (sent.level == kRecessive && sent.field == Field::AckSlot)
        return true;
    if (sent.level == kRecessive && sent.field == Field::Arbitration && !sent.stuff) {
        lose_arbitration(cell_end(), host);
        return true;
    }
    // A recessive stuff bit read dominant during arbitration is a stuff
    // error that leaves TEC alone (rule 3, exception 2).
    if (sent.level == kRecessive && sent.field == Field::Arbitration) {
        error(ErrorType::Stuff, host, false);
        return false;
    }
    error(ErrorType::Bit, host);
    return false;
}

void Node::lose_arbitration(uint64_t when, NodeHost &host) {
    transmitting_ = role_tx_ = false;
    Report r{when, id_, Report::Kind::ArbitrationLost};
    r.transmitting = true;
    r.to_controller = !tx_babble_;
    host.report(r);
}

void Node::decoded(Decoder::Step s, NodeHost &host) {
    switch (s) {
    case Decoder::Step::StuffError: error(ErrorType::Stuff, host); break;
    case Decoder::Step::FormError: error(ErrorType::Form, host); break;
    case Decoder::Step::CrcError: error(ErrorType::Crc, host); break;
    case Decoder::Step::CrcDelim:
        if (!transmitting_ && dec_.crc_ok() && !host.ack_suppressed(cell_end()) && !silent())
            next_drive_ = kDominant;
        break;
    case Decoder::Step::Valid:
        if (!transmitting_)
            succeed_reception(cell_end(), dec_.frame(), host);
        break;
    case Decoder::Step::End:
        if (transmitting_)
            succeed_transmission(cell_end(), host);
        mode_ = Mode::Intermission;
        transmitting_ = false;
        space_bits_ = 0;
        break;
    case Decoder::Step::None:
    case Decoder::Step::AckSlot: break;
    }
}

void Node::succeed_transmission(uint64_t when, NodeHost &host) {
    Report r{when, id_, Report::Kind::Transmitted};
    r.frame = tx_frame_;
    r.transmitting = true;
    r.to_controller = !tx_babble_;
    host.report(r);
    bool changed = ec_.transmit_success();
    Report c{when, id_, changed ? Report::Kind::State : Report::Kind::Counters};
    c.counters = ec_.counters();
    host.report(c);
}

void Node::succeed_reception(uint64_t when, const Frame &f, NodeHost &host) {
    if (host.first_delivery(sof_)) {
        Report l{when, id_, Report::Kind::Log};
        l.frame = f;
        host.report(l);
    }
    Report r{when, id_, Report::Kind::Received};
    r.frame = f;
    host.report(r);
    if (silent())
        return;
    bool changed = ec_.receive_success();
    Report c{when, id_, changed ? Report::Kind::State : Report::Kind::Counters};
    c.counters = ec_.counters();
    host.report(c);
}

// The error flag starts with the next bit.  Its kind follows the state in
// which the error was found; the counters change as the flag starts, and a
// node they take to bus-off sends no flag at all.
void Node::error(ErrorType type, NodeHost &host, bool counts) {
    Report r{cell_end(), id_, Report::Kind::Error, type, role_tx_};
    r.to_controller = !(role_tx_ && tx_babble_);
    host.report(r);
    transmitting_ = false;
    // A silent node's flag is the passive one (recessive) and costs nothing.
    bool quiet = silent();
    counts = counts && !quiet;
    flag_active_ = !ec_.passive() && !quiet;
    // An error-passive transmitter's ACK error counts only if its passive
    // flag meets a dominant bit (rule 3, exception 1).
    ack_exception_ = role_tx_ && type == ErrorType::Ack && ec_.passive();
    if (counts && !ack_exception_)
        publish(host, role_tx_ ? ec_.transmit_error() : ec_.receive_error());
    mode_ = Mode::ErrorFlag;
    flag_bits_ = equal_run_ = 0;
    if (ec_.bus_off()) {
        mode_ = Mode::BusOff;
        recessive_run_ = occurrences_ = 0;
        return;
    }
    next_drive_ = flag_active_ ? kDominant : kRecessive;
}

void Node::count_severe(NodeHost &host) {
    if (silent())
        return;
    publish(host, role_tx_ ? ec_.transmit_error() : ec_.receive_error_severe());
    if (ec_.bus_off()) {
        mode_ = Mode::BusOff;
        recessive_run_ = occurrences_ = 0;
        next_drive_ = kRecessive;
    }
}

// Active flag: 6 dominant bits; reading recessive in it is a bit error that
// costs 8 (rules 4, 5).  Passive flag: recessive until 6 equal bits in a row
// were read.
void Node::flag_bit(bool level, NodeHost &host) {
    ++flag_bits_;
    if (flag_active_) {
        if (level == kRecessive)
            count_severe(host);
        if (mode_ == Mode::BusOff)
            return;
        if (flag_bits_ < kFlagBits) {
            next_drive_ = kDominant;
            return;
        }
    } else {
        equal_run_ = (flag_bits_ > 1 && level == equal_level_) ? equal_run_ + 1 : 1;
        equal_level_ = level;
        if (ack_exception_ && level == kDominant) {
            ack_exception_ = false;
            publish(host, ec_.transmit_error());
            if (ec_.bus_off()) {
                mode_ = Mode::BusOff;
                recessive_run_ = occurrences_ = 0;
                return;
            }
        }
        if (equal_run_ < kFlagBits)
            return;
    }
    ack_exception_ = false;
    mode_ = Mode::ErrorDelim;
    delim_started_ = false;
    dominant_after_ = delim_bits_ = 0;
}

// After its flag a node waits for a recessive bit, then 7 more: the 8-bit
// delimiter.  Dominant bits while it waits are other nodes' flags: a
// receiver's first one costs 8 (rule 2), and every 8th costs 8 (rule 6).
void Node::delimiter_bit(bool level, NodeHost &host) {
    if (!delim_started_) {
        if (level == kRecessive) {
            delim_started_ = true;
            delim_bits_ = 1;
            return;
        }
        ++dominant_after_;
        if ((dominant_after_ == 1 && !role_tx_) || dominant_after_ % 8 == 0)
            count_severe(host);
        return;
    }
    if (level == kDominant) {
        error(ErrorType::Form, host);
        return;
    }
    if (++delim_bits_ == kDelimiterBits) {
        mode_ = Mode::Intermission;
        space_bits_ = 0;
    }
}

// Rule 12: back to error-active after 128 runs of 11 recessive bits.
void Node::bus_off_bit(bool level, NodeHost &host) {
    if (level == kDominant) {
        recessive_run_ = 0;
        return;
    }
    if (++recessive_run_ < kIdleRun)
        return;
    recessive_run_ = 0;
    if (++occurrences_ < kRecoveryRuns)
        return;
    publish(host, ec_.recover_from_bus_off());
    mode_ = Mode::Idle;
    role_tx_ = false;
    try_start(host);
}

uint64_t Node::recessive_needed() const {
    if (mode_ == Mode::BusOff)
        return static_cast<uint64_t>(kRecoveryRuns - occurrences_) * kIdleRun - recessive_run_;
    if (mode_ == Mode::Integrating)
        return static_cast<uint64_t>(kIdleRun - recessive_run_);
    return 0;
}

bool Node::suspends() const { return role_tx_ && ec_.passive(); }

// One recessive sample of the intermission or the suspend field.
void Node::count_space_bit() {
    if (mode_ == Mode::Intermission && ++space_bits_ == kIntermissionBits) {
        space_bits_ = 0;
        mode_ = suspends() ? Mode::Suspend : Mode::Idle;
    } else if (mode_ == Mode::Suspend && ++space_bits_ == kSuspendBits) {
        space_bits_ = 0;
        mode_ = Mode::Idle;
    }
}

uint64_t Node::space_left() const {
    if (mode_ == Mode::Intermission)
        return static_cast<uint64_t>(kIntermissionBits - space_bits_ + (suspends() ? kSuspendBits : 0));
    if (mode_ == Mode::Suspend)
        return static_cast<uint64_t>(kSuspendBits - space_bits_);
    return 0;
}

void Node::skip_idle_until(uint64_t t) {
    if (sampled_)
        begin_cell();
    if (sample_time() >= t)
        return;
    uint64_t k = (t - 1 - sample_time()) / bit_ns_ + 1;
    cell_start_ += k * bit_ns_;
    if (mode_ == Mode::BusOff) {
        uint64_t total = recessive_run_ + k;
        occurrences_ += static_cast<int>(total / kIdleRun);
        recessive_run_ = static_cast<int>(total % kIdleRun);
    } else if (mode_ == Mode::Integrating) {
        recessive_run_ += static_cast<int>(k);
    } else {
        // At most 11 samples; the caller knows that the node has nothing to
        // start at the one that makes it idle, as end_of_frame_space would.
        for (uint64_t n = std::min(k, space_left()); n > 0; --n)
            count_space_bit();
    }
}

// The state the bit engine leaves after the sample of the last EOF bit.
void Node::finish_frame_at_once(uint64_t sof, size_t bits, bool was_transmitter) {
    cell_start_ = sof + (bits - 1) * bit_ns_;
    sampled_ = true;
    drive_ = next_drive_ = kRecessive;
    mode_ = Mode::Intermission;
    space_bits_ = 0;
    transmitting_ = false;
    role_tx_ = was_transmitter;
    sof_ = sof;
}

} // namespace can
