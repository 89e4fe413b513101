// One node's CAN protocol engine as the bus drives it bit by bit: its bit
// clock, what it drives, and the transmit, receive and error-signalling
// states of ISO 11898-1.  It takes one sample per bit cell and decides what
// it drives in the next cell.
#pragma once

#include "can/confinement.h"
#include "can/controller.h"
#include "can/decoder.h"
#include "can/faults.h"

#include <optional>
#include <set>
#include <vector>

namespace can {

// Everything a node tells the outside, stamped with the end of the bit cell
// in which it happened; the bus releases these in time order.
struct Report {
    enum class Kind : uint8_t { ArbitrationLost, Error, Transmitted, Received, State, Counters, Log };
    uint64_t when;
    int node;
    Kind kind;
    ErrorType error = ErrorType::Bit;
    bool transmitting = false;
    bool to_controller = true; // false for what a babbling node's fault sent
    Frame frame{};
    Counters counters{};
    uint64_t seq = 0;
    bool posted = false; // the bus gave it to the node's Inbox: its controller has it
};

class NodeHost {
public:
    virtual ~NodeHost() = default;
    virtual void report(Report r) = 0;
    // The frame the node sends next, if any; `babble` tells whether a babble
    // fault supplied it.
    virtual std::optional<Frame> offer(int node, uint64_t when, bool &babble) = 0;
    virtual bool ack_suppressed(uint64_t when) const = 0;
    // A receiver logs each frame once, at its first valid instant.
    virtual bool first_delivery(uint64_t sof) = 0;
};

class Node {
public:
    enum class Mode : uint8_t { Idle, Integrating, Frame, ErrorFlag, ErrorDelim, Intermission, Suspend, BusOff };

    Node(int id, Controller *c, uint64_t bit_ns, uint64_t sample_ns, uint64_t sjw_ns)
        : id_(id), ctl_(c), bit_ns_(bit_ns), sample_ns_(sample_ns), sjw_ns_(sjw_ns) {}

    // --- bit clock ---
    uint64_t bit_ns() const { return bit_ns_; }
    uint64_t sjw_ns() const { return sjw_ns_; }
    uint64_t sample_ns() const { return sample_ns_; }
    uint64_t cell_start() const { return cell_start_; }
    uint64_t sample_time() const { return cell_start_ + sample_ns_; }
    uint64_t next_time() const { return sampled_ ? cell_start_ + bit_ns_ : sample_time(); }
    bool sampled() const { return sampled_; }
    bool drive() const { return drive_; }
    // The next cell begins: what was decided at the sample is driven.
    void begin_cell();
    // Hard synchronisation on a recessive-to-dominant edge at `t`.
    bool hard_syncs() const;
    void hard_sync(uint64_t t);
    // Resynchronisation inside a frame: the cell moves by the phase error,
    // at most the synchronisation jump width.
    bool resyncs() const { return connected_ && in_traffic() && drive_; }
    void resync(uint64_t t);

    // --- the protocol ---
    void sample(bool level, NodeHost &host);
    // Whether samples in this mode can be hit by a bit-flip fault.
    bool in_traffic() const { return mode_ == Mode::Frame || mode_ == Mode::ErrorFlag || mode_ == Mode::ErrorDelim; }

    // --- attachment and requests ---
    Controller *controller() const { return ctl_; }
    bool connected() const { return connected_; }
    void disconnect() { connected_ = false; }
    void reconnect();
    // A new bit clock from `t`: a cell starts there and the node integrates.
    void retime(uint64_t bit_ns, uint64_t sample_ns, uint64_t sjw_ns, uint64_t t);
    // The controller is off the protocol (Controller::silent) at the current cell.
    bool silent() const { return ctl_->silent(cell_start_); }
    void request(uint64_t t);
    bool wants_at(uint64_t t) const { return wants_ && wake_at_ <= t; }
    // The controller has nothing to send after the frame on the bus: no
    // request is pending unless one for later was announced.
    void nothing_more() { wants_ = wants_ && !later_.empty(); }
    bool wants() const { return wants_; }
    uint64_t wake_at() const { return wake_at_; }

    Mode mode() const { return mode_; }
    bool starting() const { return mode_ == Mode::Frame && transmitting_ && tx_pos_ == 0; }
    const std::vector<Bit> &tx_bits() const { return tx_; }
    const Frame &tx_frame() const { return tx_frame_; }

    // Recessive samples still needed to leave bus-off or integration, 0 if
    // the node is in neither.
    uint64_t recessive_needed() const;
    // Samples left in the intermission and, for an error-passive node that
    // transmitted, the suspend field: the last makes the node idle.  0 in
    // any other mode.
    uint64_t space_left() const;
    // Samples strictly before `t` pass with the bus idle (recessive).
    void skip_idle_until(uint64_t t);

    // The frame at once (Bus's fast path): the node took part in a frame from
    // SOF at `sof` of `bits` bits, as its transmitter or a receiver.
    void finish_frame_at_once(uint64_t sof, size_t bits, bool was_transmitter);
    // Counter updates the fast path applies at the instants the bit engine would.
    void succeed_transmission(uint64_t when, NodeHost &host);
    void succeed_reception(uint64_t when, const Frame &f, NodeHost &host);
    void lose_arbitration(uint64_t when, NodeHost &host);

private:
    uint64_t cell_end() const { return cell_start_ + bit_ns_; }
    void publish(NodeHost &host, bool state_changed);
    void try_start(NodeHost &host);
    void start_receiving(bool sof_level, NodeHost &host);
    void frame_bit(bool level, NodeHost &host);
    bool transmitter_check(bool level, NodeHost &host);
    void decoded(Decoder::Step s, NodeHost &host);
    void error(ErrorType type, NodeHost &host, bool counts = true);
    void flag_bit(bool level, NodeHost &host);
    void delimiter_bit(bool level, NodeHost &host);
    void end_of_frame_space(NodeHost &host);
    void bus_off_bit(bool level, NodeHost &host);
    bool suspends() const;
    void count_space_bit();
    void count_severe(NodeHost &host);

    int id_;
    Controller *ctl_;
    uint64_t bit_ns_, sample_ns_, sjw_ns_;
    uint64_t cell_start_ = 0;
    bool sampled_ = false;
    bool drive_ = true, next_drive_ = true;
    bool connected_ = true;
    Mode mode_ = Mode::Idle;
    ErrorCounters ec_;

    bool wants_ = false;
    uint64_t wake_at_ = 0;
    // Requests later than wake_at_: a controller whose next frame is not
    // due when asked at wake_at_ is asked again at each.
    std::set<uint64_t> later_;

    // the frame in progress
    Decoder dec_;
    uint64_t sof_ = 0;
    bool transmitting_ = false, role_tx_ = false, tx_babble_ = false;
    std::vector<Bit> tx_;
    size_t tx_pos_ = 0;
    Frame tx_frame_{};

    // error signalling and the spaces between frames
    bool flag_active_ = false, ack_exception_ = false;
    int flag_bits_ = 0, equal_run_ = 0;
    bool equal_level_ = false;
    int dominant_after_ = 0, delim_bits_ = 0, space_bits_ = 0;
    bool delim_started_ = false;
    int recessive_run_ = 0, occurrences_ = 0;
};

} // namespace can
