#include "boards/master_standin.h"

#include "protocol.h"

#include <stdexcept>
#include <string>

namespace pic18 {

namespace {

uint8_t signed_byte(int v, const char *what) {
    if (v < -128 || v > 127)
        throw std::invalid_argument(std::string("master stand-in: ") + what + " " + std::to_string(v) +
                                    " does not fit a signed byte (-128..127)");
    return static_cast<uint8_t>(v & 0xFF);
}

uint8_t unsigned_byte(int v, const char *what) {
    if (v < 0 || v > 255)
        throw std::invalid_argument(std::string("master stand-in: ") + what + " " + std::to_string(v) +
                                    " does not fit an unsigned byte (0..255)");
    return static_cast<uint8_t>(v);
}

int as_signed(uint8_t b) { return b < 128 ? b : b - 256; }

can::Frame packet(int kind, int scu) {
    if (scu < 0 || scu >= PROTO_N_SCU)
        throw std::invalid_argument("master stand-in: SCU " + std::to_string(scu) + " is out of range 0..7");
    can::Frame f;
    f.id = PROTO_ID(kind, scu);
    f.dlc = PROTO_DLC;
    return f;
}

template <class P> std::optional<P> last_of(const std::vector<P> &v, int scu) {
    for (auto it = v.rbegin(); it != v.rend(); ++it)
        if (it->scu == scu)
            return *it;
    return std::nullopt;
}

} // namespace

MasterStandin::MasterStandin(can::Bus &bus, uint64_t tcy_ps) : bus_(bus), tcy_ps_(tcy_ps), node_(bus.attach(*this)) {}

void MasterStandin::actuate(uint64_t cycle, int scu, uint8_t flags, std::array<int, 3> position_deg,
                            std::array<int, 3> ticks) {
    can::Frame f = packet(PROTO_KIND_ACT0, scu);
    f.data[ACT0_FLAGS] = flags;
    for (int i = 0; i < PROTO_N_SERVOS; ++i) {
        f.data[ACT0_POS(i)] = signed_byte(position_deg[static_cast<std::size_t>(i)], "position");
        f.data[ACT0_TICKS(i)] = unsigned_byte(ticks[static_cast<std::size_t>(i)], "trajectory duration");
    }
    f.data[ACT0_SEQ] = seq_++;
    queue(cycle, f);
}

void MasterStandin::set_param(uint64_t cycle, int scu, uint8_t param, std::array<int, 3> values) {
    can::Frame f = packet(PROTO_KIND_ACT1, scu);
    f.data[ACT1_PARAM] = param;
    for (int i = 0; i < PROTO_N_SERVOS; ++i)
        f.data[ACT1_VALUE(i)] = unsigned_byte(values[static_cast<std::size_t>(i)], "parameter value");
    f.data[ACT1_SEQ] = seq_++;
    queue(cycle, f);
}

// Only the front frame is ever requested, so when the bus asks it is due.
void MasterStandin::queue(uint64_t cycle, const can::Frame &f) {
    queue_.emplace_back(cycle * tcy_ps_ / 1000, f);
    if (queue_.size() == 1)
        bus_.frame_ready(node_, queue_.front().first);
}

std::optional<can::Frame> MasterStandin::next_frame(uint64_t now_ns) {
    if (queue_.empty() || queue_.front().first > now_ns)
        return std::nullopt;
    return queue_.front().second;
}

void MasterStandin::on_transmitted(uint64_t, const can::Frame &) {
    queue_.pop_front();
    ++sent_;
    if (!queue_.empty())
        bus_.frame_ready(node_, queue_.front().first);
}

void MasterStandin::on_received(uint64_t when_ns, const can::Frame &f) {
    bool ours = !f.extended && !f.remote && f.dlc == PROTO_DLC && PROTO_ID_VALID(f.id);
    int kind = ours ? PROTO_ID_KIND(f.id) : -1;
    uint64_t cycle = (when_ns * 1000 + tcy_ps_ - 1) / tcy_ps_;
    int scu = PROTO_ID_SCU(f.id);
    if (kind == PROTO_KIND_SENS0)
        sensor0_.push_back(decode0(cycle, scu, f));
    else if (kind == PROTO_KIND_SENS1)
        sensor1_.push_back(decode1(cycle, scu, f));
    else
        ++unexpected_;
}

SensorPacket0 MasterStandin::decode0(uint64_t cycle, int scu, const can::Frame &f) {
    SensorPacket0 p{cycle, scu, f.data[SENS0_STATE], {}, {}, f.data[SENS0_SEQ]};
    for (int i = 0; i < PROTO_N_SERVOS; ++i) {
        p.position_deg[static_cast<std::size_t>(i)] = as_signed(f.data[SENS0_POS(i)]);
        p.current[static_cast<std::size_t>(i)] = f.data[SENS0_CURRENT(i)];
    }
    return p;
}

SensorPacket1 MasterStandin::decode1(uint64_t cycle, int scu, const can::Frame &f) {
    SensorPacket1 p{cycle, scu, {}, {}, f.data[SENS1_SEQ]};
    for (int i = 0; i < PROTO_N_SERVOS; ++i)
        p.velocity_deg_s[static_cast<std::size_t>(i)] = as_signed(f.data[SENS1_VEL(i)]) * PROTO_VEL_UNIT_DEG_S;
    for (int i = 0; i < PROTO_N_SPECIAL; ++i)
        p.special[static_cast<std::size_t>(i)] = f.data[SENS1_SPECIAL(i)];
    return p;
}

std::optional<SensorPacket0> MasterStandin::last_sensor0(int scu) const { return last_of(sensor0_, scu); }
std::optional<SensorPacket1> MasterStandin::last_sensor1(int scu) const { return last_of(sensor1_, scu); }

} // namespace pic18
