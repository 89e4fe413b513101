// A multi-node CAN bus in bus time (nanoseconds).  Nodes are Controllers with
// their own bit time; the bus is wired-AND (dominant wins) and each node
// samples it once per bit at its sample point.  A clean frame between nodes
// on the bus's bit time is computed at once; a frame with a fault in it, or
// with a node on another bit time, is run bit by bit.  Both give the same
// results (tests compare them).  Nodes hard-synchronise on SOF and
// resynchronise on recessive-to-dominant edges by up to their SJW.  Independent of the MCU model: a System runs
// it in lock-step through next_event_time() and advance_to().
#pragma once

#include "can/controller.h"
#include "can/faults.h"
#include "can/node.h"

#include <atomic>
#include <functional>
#include <queue>
#include <vector>

namespace can {

// A node's bit timing in bus nanoseconds (from the start of its bit cell).
struct NodeTiming {
    uint64_t bit_ns;
    uint64_t sample_ns;
    uint64_t sjw_ns;
};

struct NodeConfig {
    uint64_t bit_ns = 0;            // 0: the bus's bit time
    unsigned sample_permille = 875; // sample point within the bit
    unsigned sjw_permille = 125;    // synchronisation jump width: 1 TQ of an 8-TQ bit
};

// A controller on a clock of its own (an MCU's CAN module) may take what
// the bus has for it as soon as the bus knows it: each report, stamped with
// its time, in time order, posted while the controller's clock stands at or
// before that time.  Its owner makes the report's callback (deliver()) when
// its clock gets there, so the bus need not stop every MCU at each report
// (decisions C23).
class Inbox {
public:
    virtual ~Inbox() = default;
    virtual void post(const Report &r) = 0;
};

// The callback a report makes on its node's controller, if any.
void deliver(Controller &c, const Report &r);

class Bus : private NodeHost {
public:
    explicit Bus(uint64_t bit_ns);

    // Returns the node's number (0, 1, ...), as fault SPECs name it.  With an
    // inbox, the controller's reports go there instead of to its callbacks.
    int attach(Controller &c, NodeConfig config = {}, Inbox *inbox = nullptr);
    // The node's bit clock changes from its first cell at or after `when`
    // (>= now()), as a controller leaving configuration mode with new bit
    // timing does; a node caught inside traffic then integrates (11
    // recessive bits) before it takes part again (decisions C17).
    void retime(int node, NodeTiming timing, uint64_t when);
    // Faults take effect from their own times; add them before the bus gets there.
    void add_fault(const Fault &f);
    // The node has a frame to offer from `when` (>= now()).  The bus asks
    // next_frame() at each chance to send until it answers none.
    // retime and frame_ready for different nodes may run on several threads
    // at once, with nothing else of the bus but now(), timing() and counters()
    // (an inbox's owner has its own).
    void frame_ready(int node, uint64_t when);

    // Runs the bus to `t` (an earlier t does nothing): every callback due by
    // then is made, in time order.
    void advance_to(uint64_t t);
    uint64_t now() const { return now_; }
    // No callback happens before this time (kForever if none is coming), and
    // nothing is asked of the controllers: reports posted to inboxes and
    // what only the observers see do not count.
    uint64_t next_event_time();

    NodeTiming timing(int node) const;
    const Counters &counters(int node) const { return published_.at(node); }
    uint64_t bit_ns() const { return bit_ns_; }
    // The shortest time from a frame's SOF to its delivery, at the fastest
    // node's bit time: a lock-step window no longer than this never delivers
    // a frame late.  Nodes retimed to a shorter bit shorten it.
    uint64_t min_frame_latency_ns() const;

    // Every frame a receiver accepted, once, at its valid instant.
    void on_frame(std::function<void(uint64_t, const Frame &)> f) { observer_ = std::move(f); }
    // Every node's change of error state (its node number and counters), at
    // its time, after the node's own on_state().
    void on_state_change(std::function<void(uint64_t, int, const Counters &)> f) { state_observer_ = std::move(f); }
    // Off: every frame bit by bit (tests compare the two).
    void set_fast_path(bool on) { fast_ = on; }
    struct Stats {
        uint64_t frames = 0;         // frames a receiver accepted (each once)
        uint64_t frames_at_once = 0; // of them, computed at once
        uint64_t samples = 0;        // bit-by-bit samples taken
        uint64_t advances = 0;       // advance_to() calls: a System's lock-step windows
    };
    const Stats &stats() const { return stats_; }

private:
    // NodeHost
    void report(Report r) override;
    std::optional<Frame> offer(int node, uint64_t when, bool &babble) override;
    bool ack_suppressed(uint64_t when) const override;
    bool first_delivery(uint64_t sof) override;

    void run(uint64_t limit);
    bool quiet() const;
    void skip_idle(uint64_t t);
    void touch();
    Node &own_node(int node);
    void take_changes();
    void step(uint64_t t);
    void release(uint64_t t);
    bool next_due(uint64_t t, Report &r);
    bool quiescent() const;
    uint64_t quiet_until() const;
    uint64_t next_change_after(uint64_t t) const;
    void apply_faults(uint64_t t);
    bool bus_level() const;
    bool seen_by(const Node &n, uint64_t t) const;
    bool flipped(int node, uint64_t t) const;
    bool ready_for_sof(const Node &n, uint64_t cell) const;
    std::vector<int> sampling_order() const;
    bool frame_at_once(uint64_t t);
    void settle_frame(int winner, uint64_t sof, const std::vector<size_t> &lost_at);
    bool acknowledged(int transmitter, uint64_t from, uint64_t to) const;
    bool clean_span(uint64_t now, uint64_t sof, const std::vector<Bit> &bits) const;

    uint64_t bit_ns_;
    uint64_t now_ = 0;
    uint64_t engine_ = 0; // the engine has processed every event before this
    std::vector<Node> nodes_;
    std::vector<Inbox *> inboxes_; // by node, or null
    std::vector<Counters> published_;
    std::vector<Counters> reported_; // by node: the counters its last report carried
    std::vector<uint8_t> changed_;   // by node: retimed or asked to send since take_changes (bytes: one thread each)
    std::atomic<bool> any_changed_{false}; // some node is marked (set by any thread)
    std::vector<Fault> faults_;
    std::vector<uint64_t> changes_; // times a stuck span or a disconnection starts or ends
    bool stuck_ = false;
    bool level_ = true;
    bool fast_ = true;
    bool flips_ = false;   // a bit-flip fault was added
    bool babbles_ = false; // a babble fault was added: a node may send what its controller does not
    // The idle bus between windows: quiescent() and quiet_until() as last
    // found, kept until something changes the nodes (touch), and the idle
    // time the nodes are yet to skip, up to skip_to_ (0: none), applied
    // before they are next used.  Skips pend only while the bus is quiet.
    enum class Quiet : uint8_t { Unknown, No, Yes };
    mutable Quiet quiet_ = Quiet::Unknown;
    mutable uint64_t quiet_until_ = 0;
    uint64_t skip_to_ = 0;
    uint64_t last_logged_sof_ = kForever;
    uint64_t seq_ = 0;
    struct Later {
        bool operator()(const Report &a, const Report &b) const {
            return a.when != b.when ? a.when > b.when : a.seq > b.seq;
        }
    };
    // Reports to release at their times: those a controller's callback takes
    // (windows end there), and those for the bus's own record and its
    // observers alone, released in the same order as the bus passes them.
    std::priority_queue<Report, std::vector<Report>, Later> reports_;
    std::priority_queue<Report, std::vector<Report>, Later> records_;
    std::function<void(uint64_t, const Frame &)> observer_;
    std::function<void(uint64_t, int, const Counters &)> state_observer_;
    Stats stats_;
};

} // namespace can
