#include "periph/can_module.h"

#include "can/bus.h"
#include "pic18/sfr_map.h"

#include <stdexcept>

namespace pic18 {

namespace b = pic18::bits;

namespace {

constexpr int kCon = 0, kSidh = 1, kSidl = 2, kEidh = 3, kEidl = 4, kDlc = 5, kData = 6;
constexpr uint16_t kFilterBase = sfr::RXF0SIDH, kMaskBase = sfr::RXM0SIDH;
// Bits of TXBnSIDL/RXBnSIDL/RXFnSIDL.
constexpr uint8_t kExide = 1u << b::TXB0SIDL::EXIDE, kSrr = 1u << b::RXB0SIDL::SRR;
constexpr uint8_t kRxful = 1u << b::RXB0CON::RXFUL, kRxm = 3u << b::RXB0CON::RXM;
constexpr uint8_t kDben = 1u << b::RXB0CON::RXB0DBEN, kRtrro = 1u << b::RXB0CON::RXRTRRO;
constexpr uint8_t kTxreq = 1u << b::TXB0CON::TXREQ, kTxpri = 3u << b::TXB0CON::TXPRI;
constexpr uint8_t kTxabt = 1u << b::TXB0CON::TXABT, kTxlarb = 1u << b::TXB0CON::TXLARB;
constexpr uint8_t kTxerr = 1u << b::TXB0CON::TXERR, kTxrtr = 1u << b::TXB0DLC::TXRTR;
// COMSTAT's error bits; the two overflow bits above them are the module's.
constexpr uint8_t kErrorBits = 0x3F;

// What a firmware write does to each byte of a buffer, CON..D7 (SIDL and
// DLC have unimplemented bits).  TXBnCON: TXPRI; TXREQ is write_txcon's (its
// clearing requests an abort) and the other bytes take writes only while it
// is clear (decisions M7).  RXBnCON: RXM, RXB0DBEN on RXB0 and a clear-only
// RXFUL (M12); the received bytes are read-only.
using BufferBits = std::array<SfrBits, CanModule::kBufferBytes>;
constexpr BufferBits kTxBits{rw(kTxpri), rw(0xFF), rw(0xEB), rw(0xFF), rw(0xFF), rw(0x4F), rw(0xFF),
                             rw(0xFF),   rw(0xFF), rw(0xFF), rw(0xFF), rw(0xFF), rw(0xFF), rw(0xFF)};
constexpr BufferBits kRxb0Bits{rw(kRxm | kDben) | clear_only(kRxful)};
constexpr BufferBits kRxb1Bits{rw(kRxm) | clear_only(kRxful)};

// RXM1:0 of RXBnCON.
enum RxMode : uint8_t { kValid = 0, kStandardOnly = 1, kExtendedOnly = 2, kAll = 3 };

// The 11 + 18 identifier bits of a SIDH/SIDL/EIDH/EIDL group; `ext` is SIDL bit 3.
struct Id {
    uint32_t sid, eid;
    bool ext;
};

Id id_of(const uint8_t *r) {
    return Id{static_cast<uint32_t>(r[0]) << 3 | r[1] >> 5,
              static_cast<uint32_t>(r[1] & 3) << 16 | static_cast<uint32_t>(r[2]) << 8 | r[3], (r[1] & kExide) != 0};
}

uint64_t field(uint8_t reg, unsigned pos, unsigned width) { return (reg >> pos) & ((1u << width) - 1); }

} // namespace

CanModule::CanModule(Core &core, SfrBus &bus, InterruptController &irq, uint64_t tcy_ps)
    : core_(core), bus_(bus), irq_(irq), tcy_ps_(tcy_ps), loopback_(this, &CanModule::on_loopback),
      report_(this, &CanModule::on_report) {
    // CANCON resets to configuration mode (0x80) and so does CANSTAT's OPMODE.
    // BRGCON1-3 and the filters and masks take writes only in configuration
    // mode; COMSTAT's overflow bits stay set until firmware clears them, its
    // error bits follow the counters (decisions M3, M11, M12).
    constexpr SfrPreWriteFn config_only = pre<&CanModule::config_only>;
    bus_.define(this, {
                          {sfr::CANCON, 0x80, rw(0xFE), nullptr, wr<&CanModule::write_cancon>},
                          {sfr::CANSTAT, 0x80, read_only, rd<&CanModule::read_canstat>},
                          {.addr = sfr::BRGCON1, .reset = 0x00, .bits = rw(0xFF), .pre_write = config_only},
                          {.addr = sfr::BRGCON2, .reset = 0x00, .bits = rw(0xFF), .pre_write = config_only},
                          {.addr = sfr::BRGCON3, .reset = 0x00, .bits = rw(0x47), .pre_write = config_only},
                          {sfr::CIOCON, 0x00, rw(0x30)},
                          {sfr::COMSTAT, 0x00, clear_only(1u << b::COMSTAT::RXB0OVFL | 1u << b::COMSTAT::RXB1OVFL)},
                          {sfr::RXERRCNT, 0x00, read_only, rd<&CanModule::read_rec>},
                          {sfr::TXERRCNT, 0x00, read_only, rd<&CanModule::read_tec>},
                          {sfr::CANSTATRO1, 0x80, read_only, rd<&CanModule::read_canstat>},
                          {sfr::CANSTATRO2, 0x80, read_only, rd<&CanModule::read_canstat>},
                          {sfr::CANSTATRO3, 0x80, read_only, rd<&CanModule::read_canstat>},
                          {sfr::CANSTATRO4, 0x80, read_only, rd<&CanModule::read_canstat>},
                      });
    // RXF0..RXF5 and RXM0/RXM1: 0xF00-0xF1F, SIDH, SIDL, EIDH, EIDL each.
    for (uint16_t a = kFilterBase; a < kMaskBase + 8; ++a)
        bus_.define(this,
                    {{.addr = a, .reset = 0x00, .bits = rw((a & 3) == 1 ? 0xEB : 0xFF), .pre_write = config_only}});
    // TXB2, TXB1, TXB0, RXB1 at their own addresses and the window at
    // 0xF60-0xF6D: the bytes live in buffers_, not in the bus, so the hooks
    // take every written bit and kTxBits/kRxb0Bits/kRxb1Bits say what a
    // write does to the buffer's byte.
    for (uint16_t base : {sfr::TXB2CON, sfr::TXB1CON, sfr::TXB0CON, sfr::RXB1CON, sfr::RXB0CON})
        for (uint16_t a = base; a < base + kBufferBytes; ++a)
            bus_.define(this, {{a, 0x00, rw(0xFF), rd<&CanModule::read_buffer_reg>, wr<&CanModule::write_buffer_reg>}});
}

int CanModule::attach(can::Bus &bus) {
    can_bus_ = &bus;
    node_ = bus.attach(*this, {}, this);
    return node_;
}

uint64_t CanModule::bit_ps() const {
    uint8_t c1 = bus_.get(sfr::BRGCON1), c2 = bus_.get(sfr::BRGCON2), c3 = bus_.get(sfr::BRGCON3);
    uint64_t tq = 1 + (field(c2, b::BRGCON2::PRSEG, 3) + 1) + (field(c2, b::BRGCON2::SEG1PH, 3) + 1) +
                  (field(c3, b::BRGCON3::SEG2PH, 3) + 1);
    // TQ = 2(BRP+1) Tosc = (BRP+1) Tcy / 2.
    return tq * (field(c1, b::BRGCON1::BRP, 6) + 1) * tcy_ps_ / 2;
}

std::optional<can::NodeTiming> CanModule::timing() {
    uint8_t c1 = bus_.get(sfr::BRGCON1), c2 = bus_.get(sfr::BRGCON2);
    uint64_t tq_ps = (field(c1, b::BRGCON1::BRP, 6) + 1) * tcy_ps_ / 2;
    if (tq_ps % 1000) {
        stop("BRGCON1 gives a TQ of " + std::to_string(tq_ps) + " ps; the CAN bus counts whole nanoseconds");
        return std::nullopt;
    }
    uint64_t tq = tq_ps / 1000;
    uint64_t sample = 1 + (field(c2, b::BRGCON2::PRSEG, 3) + 1) + (field(c2, b::BRGCON2::SEG1PH, 3) + 1);
    return can::NodeTiming{bit_ps() / 1000, sample * tq, (field(c1, b::BRGCON1::SJW, 2) + 1) * tq};
}

void CanModule::stop(const std::string &why) {
    if (fault_.empty())
        fault_ = why;
    core_.note_fault();
}

// ---- CANCON, CANSTAT, configuration registers ----

void CanModule::write_cancon(uint16_t, uint8_t old_value, uint8_t new_value) {
    auto reqop = static_cast<uint8_t>(field(new_value, b::CANCON::REQOP, 3));
    request_mode(reqop & 4 ? Mode::Config : static_cast<Mode>(reqop));
    bool abat = (new_value >> b::CANCON::ABAT) & 1, was = (old_value >> b::CANCON::ABAT) & 1;
    if (abat && !was)
        core_.end_window_now();
    if (abat && !was)
        for (int i = 0; i < 3; ++i)
            abort(i);
}

// CANSTAT (and its mirrors CANSTATRO1-4): OPMODE and ICODE, computed.
uint8_t CanModule::read_canstat(uint16_t) {
    return static_cast<uint8_t>(static_cast<uint8_t>(opmode_) << b::CANSTAT::OPMODE | icode() << b::CANSTAT::ICODE);
}

// ICODE: the highest-priority source whose flag and enable are both set,
// in the order error, TXB2, TXB1, TXB0, RXB1, RXB0, wake-up.
uint8_t CanModule::icode() const {
    uint8_t pending = bus_.get(sfr::PIR3) & bus_.get(sfr::PIE3);
    static constexpr std::array<std::pair<uint8_t, uint8_t>, 7> kOrder{{{b::PIR3::ERRIF, 1},
                                                                        {b::PIR3::TXB2IF, 2},
                                                                        {b::PIR3::TXB1IF, 3},
                                                                        {b::PIR3::TXB0IF, 4},
                                                                        {b::PIR3::RXB1IF, 5},
                                                                        {b::PIR3::RXB0IF, 6},
                                                                        {b::PIR3::WAKIF, 7}}};
    for (auto [bit, code] : kOrder)
        if ((pending >> bit) & 1)
            return code;
    return 0;
}

uint8_t CanModule::config_only(uint16_t, uint8_t old_value, uint8_t new_value) {
    return opmode_ == Mode::Config ? new_value : old_value;
}

// The counters are 8 bits; in bus-off TEC (256 and more) reads 255.
uint8_t CanModule::read_tec(uint16_t) { return static_cast<uint8_t>(std::min(counters().tec, 255)); }
uint8_t CanModule::read_rec(uint16_t) { return static_cast<uint8_t>(std::min(counters().rec, 255)); }

// ---- Buffers and the window ----

CanModule::Buffer CanModule::window() const {
    switch (field(bus_.get(sfr::CANCON), b::CANCON::WIN, 3)) {
    case 2: return TXB2;
    case 3: return TXB1;
    case 4: return TXB0;
    case 5: return RXB1;
    default: return RXB0; // 000, and 001/110/111 (decisions.md)
    }
}

CanModule::Buffer CanModule::buffer_at(uint16_t addr) const {
    switch (addr & 0xFF0) {
    case sfr::TXB2CON: return TXB2;
    case sfr::TXB1CON: return TXB1;
    case sfr::TXB0CON: return TXB0;
    case sfr::RXB1CON: return RXB1;
    default: return window();
    }
}

uint8_t CanModule::read_buffer_reg(uint16_t addr) { return buffers_[buffer_at(addr)][addr & 0x0F]; }

void CanModule::write_buffer_reg(uint16_t addr, uint8_t, uint8_t new_value) {
    write_buffer(buffer_at(addr), addr & 0x0F, new_value);
}

// A firmware write to a buffer byte, by kTxBits/kRxb0Bits/kRxb1Bits.
void CanModule::write_buffer(Buffer buf, int offset, uint8_t value) {
    if (is_tx(buf) && offset == kCon) {
        write_txcon(buf, value);
        return;
    }
    if (is_tx(buf) && (buffers_[buf][kCon] & kTxreq))
        return;
    const BufferBits &bits = is_tx(buf) ? kTxBits : buf == RXB0 ? kRxb0Bits : kRxb1Bits;
    uint8_t &reg = buffers_[buf][offset];
    reg = bits[offset].store(reg, value);
}

void CanModule::write_txcon(Buffer buf, uint8_t value) {
    uint8_t &con = buffers_[buf][kCon];
    int i = tx_index(buf);
    con = kTxBits[kCon].store(con, value);
    bool req = value & kTxreq, was = con & kTxreq;
    // The bus must learn of a request or an abort at its cycle, before other
    // MCUs run past what it causes (a lost arbitration 2 bits after SOF).
    if (req != was)
        core_.end_window_now();
    if (req && !was) {
        std::optional<can::Frame> f = frame_of(buf);
        if (!f)
            return;
        con = static_cast<uint8_t>((con & ~(kTxabt | kTxlarb | kTxerr)) | kTxreq);
        tx_[i] = Request{true, false, to_ns(core_.now()), *f};
        if (opmode_ == Mode::Loopback)
            start_loopback(i);
        else
            offer_pending();
    } else if (!req && was) {
        abort(i);
    }
}

// The frame a TX buffer holds; EXIDE=1 makes SID10:0 the top of a 29-bit ID.
std::optional<can::Frame> CanModule::frame_of(Buffer buf) {
    const Bytes &r = buffers_[buf];
    Id id = id_of(&r[kSidh]);
    can::Frame f;
    f.extended = id.ext;
    f.id = id.ext ? id.sid << 18 | id.eid : id.sid;
    f.remote = r[kDlc] & kTxrtr;
    f.dlc = r[kDlc] & 0x0F;
    if (f.dlc > 8) {
        stop("TXB" + std::to_string(tx_index(buf)) + "DLC above 8 is not modelled");
        return std::nullopt;
    }
    for (int k = 0; k < 8; ++k)
        f.data[k] = f.remote || k >= f.dlc ? 0 : r[kData + k];
    return f;
}

// ---- Modes ----

// A mode request completes at once unless this node has a frame on the bus;
// then it completes when that attempt ends (decisions.md).
void CanModule::request_mode(Mode m) {
    if (m == opmode_ && !requested_)
        return;
    if (in_flight_ >= 0 || looping_ >= 0) {
        requested_ = m;
        return;
    }
    enter_mode(m);
}

void CanModule::enter_mode(Mode m) {
    requested_.reset();
    if (m == opmode_)
        return;
    if (opmode_ == Mode::Config && (m == Mode::Normal || m == Mode::ListenOnly) && !can_bus_) {
        stop("CAN module left configuration mode for the bus, but no CAN bus is attached");
        return;
    }
    if (opmode_ == Mode::Config && can_bus_)
        apply_timing();
    opmode_ = m;
    uint64_t now = to_ns(core_.now());
    // Keep the mode in force at the bus's now and every later change.
    while (can_bus_ && modes_.size() > 1 && modes_[1].first <= can_bus_->now())
        modes_.erase(modes_.begin());
    modes_.emplace_back(now, m);
    if (m == Mode::Normal)
        offer_pending();
    if (m == Mode::Loopback)
        start_next_loopback();
}

// BRGCON1-3 can change only in configuration mode, so leaving it is when
// the bus node takes them (decisions M4).
void CanModule::apply_timing() {
    std::optional<can::NodeTiming> t = timing();
    if (!t)
        return;
    can::NodeTiming now = can_bus_->timing(node_);
    if (t->bit_ns != now.bit_ns || t->sample_ns != now.sample_ns || t->sjw_ns != now.sjw_ns)
        can_bus_->retime(node_, *t, to_ns(core_.now()));
}

bool CanModule::silent(uint64_t when) const {
    Mode m = modes_.front().second;
    for (const auto &[from, mode] : modes_)
        if (from <= when)
            m = mode;
    return m != Mode::Normal;
}

bool CanModule::on_bus() const { return opmode_ == Mode::Normal && can_bus_; }

// ---- Transmission ----

void CanModule::offer_pending() {
    if (!on_bus())
        return;
    for (const Request &r : tx_)
        if (r.pending) {
            can_bus_->frame_ready(node_, std::max(r.from_ns, can_bus_->now()));
            return;
        }
}

// The highest TXPRI among buffers requested by `by_ns`; equal priorities go
// to the higher buffer number (decisions.md).  -1: none.
int CanModule::next_pending(uint64_t by_ns) const {
    int best = -1, best_pri = -1;
    for (int i = 2; i >= 0; --i) {
        int pri = buffers_[tx_buffer(i)][kCon] & kTxpri;
        if (tx_[i].pending && tx_[i].from_ns <= by_ns && pri > best_pri)
            best = i, best_pri = pri;
    }
    return best;
}

std::optional<can::Frame> CanModule::next_frame(uint64_t now) {
    in_flight_ = on_bus() ? next_pending(now) : -1;
    if (in_flight_ < 0)
        return std::nullopt;
    return tx_[in_flight_].frame;
}

// Another buffer requested, whatever its time: the one on the bus is not counted.
bool CanModule::more_to_send() const {
    for (int i = 0; i < 3; ++i)
        if (tx_[i].pending && i != in_flight_)
            return true;
    return false;
}

// An abort takes effect at once for a buffer not on the bus; a frame on the
// bus finishes its attempt, and only a failed attempt is then aborted.
void CanModule::abort(int i) {
    Request &r = tx_[i];
    if (!r.pending)
        return;
    if (i == in_flight_ || i == looping_) {
        r.abort = true;
        return;
    }
    r.pending = false;
    uint8_t &con = buffers_[tx_buffer(i)][kCon];
    con = static_cast<uint8_t>((con & ~kTxreq) | kTxabt);
}

void CanModule::end_attempt() {
    int i = in_flight_;
    in_flight_ = -1;
    if (i >= 0 && tx_[i].abort) {
        tx_[i].abort = false;
        abort(i);
    }
    if (requested_)
        enter_mode(*requested_);
}

void CanModule::on_arbitration_lost(uint64_t) {
    ++stats_.lost_arbitration;
    if (in_flight_ >= 0)
        buffers_[tx_buffer(in_flight_)][kCon] |= kTxlarb;
    end_attempt();
}

// IRXIF flags any error in a frame, TXERR an error in this node's own frame.
void CanModule::on_error(uint64_t, can::ErrorType, bool transmitting) {
    ++stats_.errors;
    if (transmitting && in_flight_ >= 0)
        buffers_[tx_buffer(in_flight_)][kCon] |= kTxerr;
    if (opmode_ == Mode::Normal || opmode_ == Mode::ListenOnly)
        irq_.raise(Irq::IRX);
    if (transmitting)
        end_attempt();
}

void CanModule::complete(int i) {
    tx_[i] = Request{};
    buffers_[tx_buffer(i)][kCon] &= static_cast<uint8_t>(~kTxreq);
    ++stats_.sent;
    static constexpr std::array<Irq, 3> kIrq{Irq::TXB0, Irq::TXB1, Irq::TXB2};
    irq_.raise(kIrq[i]);
}

void CanModule::on_transmitted(uint64_t, const can::Frame &) {
    int i = in_flight_;
    if (i >= 0)
        complete(i);
    in_flight_ = -1;
    if (requested_)
        enter_mode(*requested_);
}

// Loopback: the frame goes from the TX buffer to the receive side inside
// the module after its length in bits at this node's bit time; the bus sees
// nothing.
void CanModule::start_loopback(int i) {
    if (looping_ >= 0)
        return;
    looping_ = i;
    uint64_t bits = static_cast<uint64_t>(can::frame_length_bits(tx_[i].frame));
    core_.schedule(loopback_, core_.now() + (bits * bit_ps() + tcy_ps_ - 1) / tcy_ps_);
}

void CanModule::on_loopback(void *self, uint64_t) {
    auto *m = static_cast<CanModule *>(self);
    int i = m->looping_;
    m->looping_ = -1;
    can::Frame f = m->tx_[i].frame;
    m->complete(i);
    m->receive(f);
    if (m->requested_)
        m->enter_mode(*m->requested_);
    if (m->opmode_ == Mode::Loopback)
        m->start_next_loopback();
}

void CanModule::start_next_loopback() {
    int i = next_pending(can::kForever);
    if (i >= 0)
        start_loopback(i);
}

// ---- Reception ----

// Mask bit 0: don't care; 1: the filter bit must equal the identifier bit.
// A filter's EXIDEN picks standard (0) or extended (1) frames.
bool CanModule::matches(int filter, int mask, const can::Frame &f) const {
    auto group = [this](uint16_t at) {
        return std::array<uint8_t, 4>{bus_.get(at), bus_.get(at + 1), bus_.get(at + 2), bus_.get(at + 3)};
    };
    std::array<uint8_t, 4> fr = group(kFilterBase + 4 * filter), mr = group(kMaskBase + 4 * mask);
    Id fl = id_of(fr.data()), mk = id_of(mr.data());
    if (fl.ext != f.extended)
        return false;
    uint32_t want = f.extended ? fl.sid << 18 | fl.eid : fl.sid;
    uint32_t care = f.extended ? mk.sid << 18 | mk.eid : mk.sid;
    return ((f.id ^ want) & care) == 0;
}

// RXB0 uses RXF0/RXF1 with RXM0, RXB1 RXF2..RXF5 with RXM1; the lowest
// matching filter is the hit.  RXM=11 takes every frame (hit: the matching
// filter if any, else the buffer's first).
std::optional<int> CanModule::accepting_filter(Buffer buf, const can::Frame &f) const {
    auto rxm = static_cast<RxMode>(field(buffers_[buf][kCon], b::RXB0CON::RXM, 2));
    if ((rxm == kStandardOnly && f.extended) || (rxm == kExtendedOnly && !f.extended))
        return std::nullopt;
    int first = buf == RXB0 ? 0 : 2, last = buf == RXB0 ? 1 : 5, mask = buf == RXB0 ? 0 : 1;
    for (int n = first; n <= last; ++n)
        if (matches(n, mask, f))
            return n;
    if (rxm == kAll)
        return first;
    return std::nullopt;
}

void CanModule::on_received(uint64_t, const can::Frame &f) {
    if (opmode_ == Mode::Normal || opmode_ == Mode::ListenOnly)
        receive(f);
}

// RXB0 has priority.  A frame RXB0 accepts while full goes to RXB1 if
// RXB0DBEN is set (FILHIT 000/001), else it is lost (RXB0OVFL).
void CanModule::receive(const can::Frame &f) {
    if (std::optional<int> hit = accepting_filter(RXB0, f)) {
        if (!(buffers_[RXB0][kCon] & kRxful))
            load(RXB0, f, static_cast<uint8_t>(*hit));
        else if (!(buffers_[RXB0][kCon] & kDben))
            overflow(b::COMSTAT::RXB0OVFL);
        else if (!(buffers_[RXB1][kCon] & kRxful))
            load(RXB1, f, static_cast<uint8_t>(*hit));
        else
            overflow(b::COMSTAT::RXB1OVFL);
        return;
    }
    if (std::optional<int> hit = accepting_filter(RXB1, f)) {
        if (!(buffers_[RXB1][kCon] & kRxful))
            load(RXB1, f, static_cast<uint8_t>(*hit));
        else
            overflow(b::COMSTAT::RXB1OVFL);
    }
}

void CanModule::load(Buffer buf, const can::Frame &f, uint8_t filhit) {
    Bytes &r = buffers_[buf];
    uint32_t sid = f.extended ? f.id >> 18 : f.id;
    r[kSidh] = static_cast<uint8_t>(sid >> 3);
    r[kSidl] = static_cast<uint8_t>((sid & 7) << 5 | (f.extended ? kExide | (f.id >> 16 & 3) : 0) |
                                    (!f.extended && f.remote ? kSrr : 0));
    r[kEidh] = f.extended ? static_cast<uint8_t>(f.id >> 8) : 0;
    r[kEidl] = f.extended ? static_cast<uint8_t>(f.id) : 0;
    r[kDlc] = static_cast<uint8_t>(f.dlc | (f.extended && f.remote ? 1u << b::RXB0DLC::RXRTR : 0));
    for (int k = 0; k < 8; ++k)
        r[kData + k] = f.data[k];
    uint8_t keep = kRxm | (buf == RXB0 ? kDben : 0);
    uint8_t hit = buf == RXB0 ? filhit & 1 : filhit;
    r[kCon] = static_cast<uint8_t>((r[kCon] & keep) | kRxful | (f.remote ? kRtrro : 0) | hit);
    ++stats_.received;
    irq_.raise(buf == RXB0 ? Irq::RXB0 : Irq::RXB1);
}

void CanModule::overflow(unsigned comstat_bit) {
    ++stats_.overflows;
    bus_.set_bit(sfr::COMSTAT, comstat_bit, true);
    irq_.raise(Irq::ERR);
}

// ---- Reports from the bus ----

// The bus posts between windows, with this MCU at or before the report's
// cycle (its windows end no later than the bus's next step, which makes
// every report), in its own order.
void CanModule::post(const can::Report &r) {
    uint64_t at = to_cycle(r.when);
    if (at < core_.now())
        throw std::logic_error("CAN report posted after its cycle");
    inbox_.push_back(r);
    if (!report_.armed() || at < report_.when())
        core_.schedule(report_, at);
}

void CanModule::on_report(void *self, uint64_t when) {
    auto *m = static_cast<CanModule *>(self);
    while (!m->inbox_.empty() && m->to_cycle(m->inbox_.front().when) <= when) {
        can::Report r = std::move(m->inbox_.front());
        m->inbox_.pop_front();
        if (r.kind == can::Report::Kind::State || r.kind == can::Report::Kind::Counters)
            m->counters_ = r.counters;
        can::deliver(*m, r);
    }
    if (!m->inbox_.empty())
        m->core_.schedule(m->report_, m->to_cycle(m->inbox_.front().when));
}

// ---- Error states ----

// COMSTAT's error bits follow the counters; ERRIF rises whenever one of
// them becomes set (decisions.md).
void CanModule::on_state(uint64_t, const can::Counters &c) { set_comstat(c); }

void CanModule::set_comstat(const can::Counters &c) {
    namespace cs = b::COMSTAT;
    bool txwarn = c.tec > 95, rxwarn = c.rec > 95 && c.rec <= 127;
    uint8_t bits =
        static_cast<uint8_t>((rxwarn << cs::RXWARN) | (txwarn << cs::TXWARN) | ((txwarn || rxwarn) << cs::EWARN) |
                             ((c.rec > 127) << cs::RXBP) | ((c.tec > 127) << cs::TXBP) | ((c.tec > 255) << cs::TXBO));
    uint8_t old = bus_.get(sfr::COMSTAT);
    bus_.set(sfr::COMSTAT, static_cast<uint8_t>((old & ~kErrorBits) | bits));
    if (bits & ~old & kErrorBits)
        irq_.raise(Irq::ERR);
}

} // namespace pic18
