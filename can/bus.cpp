#include "can/bus.h"

#include "can/prng.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace can {

namespace {
template <class... F> struct Overload : F... { using F::operator()...; };
template <class... F> Overload(F...) -> Overload<F...>;

bool in_span(uint64_t t, uint64_t from, uint64_t to) { return from <= t && t < to; }

// The shortest bit on the bus: its own, or a node's on another bit time.
uint64_t shortest_bit(uint64_t bus_bit, const std::vector<Node> &nodes) {
    for (const Node &n : nodes)
        bus_bit = std::min(bus_bit, n.bit_ns());
    return bus_bit;
}
} // namespace

Bus::Bus(uint64_t bit_ns) : bit_ns_(bit_ns) {
    if (bit_ns == 0)
        throw std::invalid_argument("CAN bit time must be positive");
}

int Bus::attach(Controller &c, NodeConfig config, Inbox *inbox) {
    uint64_t bit = config.bit_ns ? config.bit_ns : bit_ns_;
    if (config.sample_permille == 0 || config.sample_permille >= 1000 || config.sjw_permille >= 1000)
        throw std::invalid_argument("CAN sample point and SJW must lie inside the bit");
    touch();
    int id = static_cast<int>(nodes_.size());
    nodes_.emplace_back(id, &c, bit, bit * config.sample_permille / 1000, bit * config.sjw_permille / 1000);
    inboxes_.push_back(inbox);
    published_.emplace_back();
    reported_.emplace_back();
    changed_.push_back(0);
    return id;
}

void Bus::retime(int node, NodeTiming timing, uint64_t when) {
    if (timing.bit_ns == 0 || timing.sample_ns == 0 || timing.sample_ns >= timing.bit_ns ||
        timing.sjw_ns >= timing.bit_ns)
        throw std::invalid_argument("CAN sample point and SJW must lie inside the bit");
    // Not before what the engine has processed: a frame at once may have run ahead of now().
    own_node(node).retime(timing.bit_ns, timing.sample_ns, timing.sjw_ns, std::max({when, now_, engine_}));
}

NodeTiming Bus::timing(int node) const {
    const Node &n = nodes_.at(node);
    return {n.bit_ns(), n.sample_time() - n.cell_start(), n.sjw_ns()};
}

uint64_t Bus::min_frame_latency_ns() const { return kMinDeliveryBits * shortest_bit(bit_ns_, nodes_); }

void Bus::add_fault(const Fault &f) {
    touch();
    auto check_node = [&](int n) {
        if (n != kAllNodes && (n < 0 || n >= static_cast<int>(nodes_.size())))
            throw std::invalid_argument("CAN fault names node " + std::to_string(n) + ", which is not attached");
    };
    std::visit(Overload{
                   [&](const BitFlipAt &x) {
                       check_node(x.node);
                       flips_ = true;
                   },
                   [&](const BitFlipRate &x) {
                       check_node(x.node);
                       flips_ = true;
                   },
                   [&](const Disconnect &x) {
                       check_node(x.node);
                       changes_.push_back(x.from);
                       changes_.push_back(x.to);
                   },
                   [&](const NoAck &) {},
                   [&](const Babble &x) {
                       check_node(x.node);
                       validate(x.frame);
                       babbles_ = true;
                       nodes_[x.node].request(x.from);
                   },
                   [&](const StuckDominant &x) {
                       changes_.push_back(x.from);
                       changes_.push_back(x.to);
                   },
               },
               f);
    faults_.push_back(f);
    std::sort(changes_.begin(), changes_.end());
}

void Bus::frame_ready(int node, uint64_t when) { own_node(node).request(std::max(when, now_)); }

// MCUs on several host threads call retime and frame_ready inside one
// lock-step window, while the bus stands still: each call changes only its
// own node and marks it.  A node takes the idle skip pending for every node
// before its first change; the bus gives the others theirs when it takes
// the marks, before it next looks at the nodes.  As touch(), in two halves.
Node &Bus::own_node(int node) {
    Node &n = nodes_.at(node);
    uint8_t &changed = changed_[static_cast<size_t>(node)];
    if (skip_to_ && !changed)
        n.skip_idle_until(skip_to_);
    changed = 1;
    any_changed_.store(true, std::memory_order_relaxed);
    return n;
}

// The window's barrier orders the marks before this.
void Bus::take_changes() {
    if (!any_changed_.load(std::memory_order_relaxed))
        return;
    any_changed_.store(false, std::memory_order_relaxed);
    for (size_t i = 0; i < nodes_.size(); ++i)
        if (!std::exchange(changed_[i], 0) && skip_to_)
            nodes_[i].skip_idle_until(skip_to_);
    skip_to_ = 0;
    quiet_ = Quiet::Unknown;
}

// A node with an inbox takes what its controller gets at once; the bus
// keeps the rest (published counters, what the observers see) as a record.
// What no controller takes (a babbling fault's frames) is dropped, and so
// are counters as they were (every clean frame's, at 0): they change nothing.
void Bus::report(Report r) {
    using K = Report::Kind;
    if (r.kind == K::Counters || r.kind == K::State) {
        Counters &last = reported_[static_cast<size_t>(r.node)];
        if (r.kind == K::Counters && r.counters == last)
            return;
        last = r.counters;
    }
    r.seq = seq_++;
    bool for_controller = r.kind != K::Log && r.kind != K::Counters && r.to_controller;
    bool record = r.kind == K::State || r.kind == K::Counters || r.kind == K::Log;
    if (Inbox *in = inboxes_[static_cast<size_t>(r.node)]) {
        r.posted = true;
        if (for_controller || r.kind == K::Counters)
            in->post(r);
        if (record)
            records_.push(r);
    } else if (for_controller) {
        reports_.push(r);
    } else if (record) {
        records_.push(r);
    }
}

std::optional<Frame> Bus::offer(int node, uint64_t when, bool &babble) {
    for (const Fault &f : faults_)
        if (const auto *b = std::get_if<Babble>(&f); b && b->node == node && in_span(when, b->from, b->to)) {
            babble = true;
            return b->frame;
        }
    babble = false;
    std::optional<Frame> f = nodes_[node].controller()->next_frame(when);
    if (f) {
        validate(*f);
        // What is not sent is zero, as receivers decode it.
        for (int i = f->remote ? 0 : f->dlc; i < 8; ++i)
            f->data[i] = 0;
    }
    return f;
}

bool Bus::ack_suppressed(uint64_t when) const {
    for (const Fault &f : faults_)
        if (const auto *n = std::get_if<NoAck>(&f); n && in_span(when, n->from, n->to))
            return true;
    return false;
}

bool Bus::first_delivery(uint64_t sof) {
    if (sof == last_logged_sof_)
        return false;
    last_logged_sof_ = sof;
    ++stats_.frames;
    return true;
}

// --- time ---

void Bus::advance_to(uint64_t t) {
    ++stats_.advances;
    take_changes();
    if (t < now_)
        return;
    run(t);
    release(t);
    now_ = t;
}

uint64_t Bus::next_event_time() {
    take_changes();
    uint64_t t = reports_.empty() ? kForever : reports_.top().when;
    if (quiet())
        return std::min(t, quiet_until_);
    for (const Node &n : nodes_)
        t = std::min(t, n.next_time());
    return std::max(t, now_);
}

void Bus::run(uint64_t limit) {
    for (;;) {
        take_changes(); // a callback released below may have asked for a frame
        if (quiet()) {
            if (quiet_until_ > limit) {
                if (limit != kForever)
                    skip_to_ = limit + 1;
                return;
            }
            skip_idle(quiet_until_);
        }
        touch();
        uint64_t t = next_change_after(engine_);
        for (const Node &n : nodes_)
            t = std::min(t, n.next_time());
        if (t > limit || t == kForever)
            return;
        release(t);
        step(t);
        engine_ = std::max(engine_, t + 1); // a frame at once moves it further
    }
}

bool Bus::quiet() const {
    if (quiet_ == Quiet::Unknown) {
        quiet_ = quiescent() ? Quiet::Yes : Quiet::No;
        if (quiet_ == Quiet::Yes)
            quiet_until_ = quiet_until();
    }
    return quiet_ == Quiet::Yes;
}

// Skipping idle time to t leaves quiet_until() where it was (the skip stops
// short of it), so the cache stays right; skips to later times compose.
void Bus::skip_idle(uint64_t t) {
    for (Node &n : nodes_)
        n.skip_idle_until(t);
    skip_to_ = 0;
}

// The nodes are about to change: they take their pending skip first.
void Bus::touch() {
    take_changes();
    if (skip_to_)
        skip_idle(skip_to_);
    quiet_ = Quiet::Unknown;
}

void deliver(Controller &c, const Report &r) {
    switch (r.kind) {
    case Report::Kind::ArbitrationLost:
        if (r.to_controller)
            c.on_arbitration_lost(r.when);
        break;
    case Report::Kind::Error:
        if (r.to_controller)
            c.on_error(r.when, r.error, r.transmitting);
        break;
    case Report::Kind::Transmitted:
        if (r.to_controller)
            c.on_transmitted(r.when, r.frame);
        break;
    case Report::Kind::Received: c.on_received(r.when, r.frame); break;
    case Report::Kind::State: c.on_state(r.when, r.counters); break;
    case Report::Kind::Counters:
    case Report::Kind::Log: break;
    }
}

// The earliest report of either queue due by t.
bool Bus::next_due(uint64_t t, Report &r) {
    bool calls = !reports_.empty() && reports_.top().when <= t;
    bool records = !records_.empty() && records_.top().when <= t;
    if (calls && records)
        calls = !Later{}(reports_.top(), records_.top());
    else if (!calls && !records)
        return false;
    auto &q = calls ? reports_ : records_;
    r = q.top();
    q.pop();
    return true;
}

void Bus::release(uint64_t t) {
    Report r{};
    while (next_due(t, r)) {
        if (r.kind == Report::Kind::State || r.kind == Report::Kind::Counters)
            published_[r.node] = r.counters;
        if (!r.posted)
            deliver(*nodes_[r.node].controller(), r);
        if (r.kind == Report::Kind::State && state_observer_)
            state_observer_(r.when, r.node, r.counters);
        if (r.kind == Report::Kind::Log && observer_)
            observer_(r.when, r.frame);
    }
}

// One instant: cells begin, faults start or end, nodes synchronise to a
// recessive-to-dominant edge, then every node whose sample point it is samples.
void Bus::step(uint64_t t) {
    for (Node &n : nodes_)
        if (n.sampled() && n.next_time() == t)
            n.begin_cell();
    apply_faults(t);
    bool was = level_;
    level_ = bus_level();
    if (was && !level_)
        for (Node &n : nodes_) {
            if (n.hard_syncs() && n.drive())
                n.hard_sync(t);
            else if (n.resyncs())
                n.resync(t);
        }
    level_ = bus_level();
    bool sampled = false;
    for (Node &n : nodes_)
        if (!n.sampled() && n.sample_time() == t) {
            n.sample(seen_by(n, t), *this);
            ++stats_.samples;
            sampled = true;
        }
    if (sampled && fast_)
        frame_at_once(t);
}

// --- faults ---

uint64_t Bus::next_change_after(uint64_t t) const {
    auto it = std::lower_bound(changes_.begin(), changes_.end(), t);
    return it == changes_.end() ? kForever : *it;
}

void Bus::apply_faults(uint64_t t) {
    stuck_ = false;
    for (const Fault &f : faults_) {
        if (const auto *s = std::get_if<StuckDominant>(&f))
            stuck_ = stuck_ || in_span(t, s->from, s->to);
        if (const auto *d = std::get_if<Disconnect>(&f)) {
            Node &n = nodes_[d->node];
            if (t == d->from && n.connected())
                n.disconnect();
            else if (t == d->to && !n.connected())
                n.reconnect();
        }
    }
}

bool Bus::bus_level() const {
    if (stuck_)
        return false;
    for (const Node &n : nodes_)
        if (n.connected() && !n.drive())
            return false;
    return true;
}

// A disconnected node reads only what it drives itself.
bool Bus::seen_by(const Node &n, uint64_t t) const {
    bool level = n.connected() ? level_ : n.drive();
    if (n.in_traffic() && flipped(static_cast<int>(&n - nodes_.data()), t))
        level = !level;
    return level;
}

bool Bus::flipped(int node, uint64_t t) const {
    for (const Fault &f : faults_) {
        if (const auto *x = std::get_if<BitFlipAt>(&f)) {
            if ((x->node == kAllNodes || x->node == node) && in_span(t, x->at, x->at + bit_ns_))
                return true;
        } else if (const auto *r = std::get_if<BitFlipRate>(&f)) {
            if ((r->node == kAllNodes || r->node == node) && in_span(t, r->from, r->to) &&
                draw(r->seed, t / bit_ns_, static_cast<uint64_t>(r->node)) < r->threshold)
                return true;
        }
    }
    return false;
}

// --- idle ---

// Nothing on the bus but recessive bits, and nothing a node does with them
// needs a callback or a choice: idle, bus-off or integrating nodes, and
// nodes counting the intermission or suspend field after a frame.
bool Bus::quiescent() const {
    if (stuck_ || !level_)
        return false;
    for (const Node &n : nodes_) {
        auto m = n.mode();
        if (m == Node::Mode::Frame || m == Node::Mode::ErrorFlag || m == Node::Mode::ErrorDelim)
            return false;
        if (!n.drive())
            return false;
    }
    return true;
}

// The first instant at which an idle bus has something to do: a node's
// request (from the sample that ends its intermission or suspend field, if
// it is in one), the end of a bus-off or an integration, a fault starting
// or ending.
uint64_t Bus::quiet_until() const {
    uint64_t t = next_change_after(engine_);
    for (const Node &n : nodes_) {
        uint64_t s0 = n.sampled() ? n.cell_start() + n.bit_ns() + (n.sample_time() - n.cell_start()) : n.sample_time();
        if (uint64_t need = n.recessive_needed()) {
            t = std::min(t, s0 + (need - 1) * n.bit_ns());
        } else if (n.wants()) {
            uint64_t left = n.space_left();
            uint64_t idle = left ? s0 + (left - 1) * n.bit_ns() : s0;
            t = std::min(
                t, n.wake_at() <= idle ? idle : idle + (n.wake_at() - idle + n.bit_ns() - 1) / n.bit_ns() * n.bit_ns());
        }
    }
    return t;
}

// --- a clean frame at once ---

// Whether the node, as the samples at t leave it, has taken its sample in
// the cell from `cell` on (or an idle skip took it, leaving it at the next
// cell), so it reads the boundary after that cell as SOF.
bool Bus::ready_for_sof(const Node &n, uint64_t cell) const {
    if (!n.connected() || n.bit_ns() != bit_ns_)
        return false;
    auto m = n.mode();
    if (n.sampled())
        return n.cell_start() == cell && (n.starting() || m == Node::Mode::Idle || m == Node::Mode::Suspend);
    return n.cell_start() == cell + bit_ns_ && m == Node::Mode::Idle && n.drive();
}

// The nodes in the order they sample within a bit (then by number): the
// bit engine's order for reports made at the same instant.
std::vector<int> Bus::sampling_order() const {
    std::vector<int> order(nodes_.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return nodes_[a].sample_ns() < nodes_[b].sample_ns(); });
    return order;
}

// After the samples at t (the cell's last, for every node on the bus's bit
// time and cell grid whatever its sample point): if nodes start a frame at
// the next boundary with nothing to disturb it, the frame's whole outcome
// is known now.  On one grid every edge of the frame falls on every node's
// cell boundary, so no node resynchronises and each reads the winner's bits.
bool Bus::frame_at_once(uint64_t t) {
    if (nodes_.size() < 2 || stuck_)
        return false;
    auto at_t =
        std::find_if(nodes_.begin(), nodes_.end(), [t](const Node &n) { return n.sampled() && n.sample_time() == t; });
    uint64_t cell = at_t->cell_start(); // step() calls this only after a sample at t
    std::vector<int> starters;
    for (const Node &n : nodes_) {
        if (!ready_for_sof(n, cell))
            return false;
        if (n.starting())
            starters.push_back(static_cast<int>(&n - nodes_.data()));
    }
    if (starters.empty())
        return false;
    auto levels_less = [&](int a, int b) {
        const auto &x = nodes_[a].tx_bits(), &y = nodes_[b].tx_bits();
        return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(),
                                            [](const Bit &p, const Bit &q) { return p.level < q.level; });
    };
    int w = *std::min_element(starters.begin(), starters.end(), levels_less);
    const std::vector<Bit> &bits = nodes_[w].tx_bits();
    uint64_t sof = cell + bit_ns_;
    if (!clean_span(t, sof, bits) || !acknowledged(w, t, sof + bits.size() * bit_ns_))
        return false;
    std::vector<size_t> lost_at(nodes_.size(), 0);
    for (int s : starters) {
        if (s == w)
            continue;
        const auto &mine = nodes_[s].tx_bits();
        size_t d = 0;
        while (d < mine.size() && d < bits.size() && mine[d].level == bits[d].level)
            ++d;
        if (d >= mine.size() || d >= bits.size() || mine[d].field != Field::Arbitration || mine[d].stuff)
            return false; // the same arbitration field: a collision, bit by bit
        lost_at[s] = d;
    }
    settle_frame(w, sof, lost_at);
    return true;
}

// The outcome the bit engine would reach: the losers' losses, every node
// after the last EOF bit, the receivers' and the transmitter's successes.
void Bus::settle_frame(int w, uint64_t sof, const std::vector<size_t> &lost_at) {
    size_t len = nodes_[w].tx_bits().size();
    Frame f = nodes_[w].tx_frame();
    const std::vector<int> order = sampling_order();
    for (int s : order)
        if (s != w && nodes_[s].starting())
            nodes_[s].lose_arbitration(sof + (lost_at[s] + 1) * bit_ns_, *this);
    for (size_t i = 0; i < nodes_.size(); ++i)
        nodes_[i].finish_frame_at_once(sof, len, static_cast<int>(i) == w);
    for (int i : order)
        if (i != w)
            nodes_[i].succeed_reception(sof + (len - 1) * bit_ns_, f, *this);
    nodes_[w].succeed_transmission(sof + len * bit_ns_, *this);
    if (!babbles_ && !nodes_[w].controller()->more_to_send())
        nodes_[w].nothing_more();
    engine_ = sof + (len - 1) * bit_ns_ + 1;
    ++stats_.frames_at_once;
}

// Some other node acknowledges, and no node goes silent or stops being
// silent during the frame (else bit by bit: who ACKs, who counts).
bool Bus::acknowledged(int transmitter, uint64_t from, uint64_t to) const {
    bool ack = false;
    for (size_t i = 0; i < nodes_.size(); ++i) {
        const Controller *c = nodes_[i].controller();
        if (c->silent(from) != c->silent(to))
            return false;
        ack = ack || (static_cast<int>(i) != transmitter && !c->silent(from));
    }
    return ack;
}

// No fault touches the frame: no change of connection or stuck level from
// the decision at `now` to its end, no flipped sample (each node's own
// sample instants), an ACK allowed in its slot.
bool Bus::clean_span(uint64_t now, uint64_t sof, const std::vector<Bit> &bits) const {
    uint64_t end = sof + bits.size() * bit_ns_;
    if (next_change_after(now + 1) < end)
        return false;
    for (size_t i = 0; i < bits.size(); ++i)
        if (bits[i].field == Field::AckSlot && ack_suppressed(sof + i * bit_ns_))
            return false;
    if (!flips_)
        return true;
    for (size_t n = 0; n < nodes_.size(); ++n)
        for (size_t i = 0; i < bits.size(); ++i)
            if (flipped(static_cast<int>(n), sof + i * bit_ns_ + nodes_[n].sample_ns()))
                return false;
    return true;
}

} // namespace can
