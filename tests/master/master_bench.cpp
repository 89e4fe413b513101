#include "master_bench.h"

#include "plant/servo_spec.h"

#include <algorithm>
#include <cmath>

namespace pic18::test {

namespace {

SlaveUnitSpec unit_spec(int scu) {
    static const auto presets = load_servo_presets(PLANT_DIR "/servos.conf");
    SlaveUnitSpec spec;
    spec.scu_id = scu;
    spec.servos = {presets.at("HS-645MG"), presets.at("HS-645MG"), presets.at("HS-311")};
    spec.leg = false;
    return spec;
}

} // namespace

// Every MCU joins the system before the bus: the master is node 0.
MasterBench::MasterBench(MasterBenchConfig config) : config_(config) {
    master_ = &system_.add(McuConfig{"master"}, FirmwareImage::load(config_.master_firmware));
    auto slave = FirmwareImage::load(SLAVE_FIRMWARE);
    for (int i = 0; i < config_.units; ++i) {
        Mcu &m = system_.add(McuConfig{"slave" + std::to_string(i)}, slave);
        units_.push_back(std::make_unique<SlaveUnit>(m, unit_spec(i)));
    }
    can::Bus &bus = system_.enable_can(1000);
    bus.on_frame([this](uint64_t ns, const can::Frame &f) { frames_.push_back({master_->can().to_cycle(ns), f}); });
    line_ = std::make_unique<SerialLine>(*master_, pc_, SerialLineConfig{config_.pc_baud, 8});
}

MasterBench::~MasterBench() = default;

// The line's frames follow each other with no gap (io/serial_line.h).
uint64_t MasterBench::send(const std::vector<uint8_t> &bytes) {
    uint64_t start = std::max(now(), line_free_);
    for (uint8_t b : bytes)
        line_->send(b);
    double bits = 10.0 * static_cast<double>(bytes.size());
    line_free_ = start + static_cast<uint64_t>(std::llround(bits * pc_bit_cycles()));
    return line_free_;
}

void MasterBench::run_until(uint64_t cycle) {
    while (now() < cycle) {
        for (auto &u : units_)
            u->advance_plant(now());
        system_.run_until(std::min(cycle, (now() / kTcyPerMs + 1) * kTcyPerMs));
    }
}

bool MasterBench::run_until_received(std::size_t count, uint64_t limit) {
    while (pc_.words.size() < count && now() < limit)
        run_until(std::min(limit, now() + kByteTcy));
    return pc_.words.size() >= count;
}

Message MasterBench::reply(std::size_t k) const {
    Message m{};
    for (std::size_t i = 0; i < m.size(); ++i)
        m[i] = static_cast<uint8_t>(pc_.words.at(k * m.size() + i).data);
    return m;
}

// The PC samples the stop bit 9.5 of its bits after the start edge.
uint64_t MasterBench::reply_end(std::size_t k) const {
    uint64_t sample = pc_.words.at(k * SERIAL_FRAME_BYTES + SERIAL_FRAME_BYTES - 1).cycle;
    return sample - static_cast<uint64_t>(std::llround(9.5 * pc_bit_cycles())) + kByteTcy;
}

std::vector<BusFrame> MasterBench::frames_with(uint32_t id, uint64_t from) const {
    std::vector<BusFrame> out;
    for (const BusFrame &f : frames_)
        if (f.frame.id == id && f.cycle >= from)
            out.push_back(f);
    return out;
}

namespace {

bool level_at(const EdgeRecorder &r, double t) {
    bool level = r.initial();
    for (const Edge &e : r.edges()) {
        if (static_cast<double>(e.cycle) > t)
            break;
        level = e.level;
    }
    return level;
}

} // namespace

std::vector<uint8_t> decode_uart(const EdgeRecorder &line, double bit) {
    std::vector<uint8_t> out;
    double busy_until = 0;
    for (const Edge &e : line.edges()) {
        double start = static_cast<double>(e.cycle);
        if (e.level || start < busy_until)
            continue;
        uint8_t b = 0;
        for (int k = 0; k < 8; ++k)
            if (level_at(line, start + (k + 1.5) * bit))
                b = static_cast<uint8_t>(b | 1u << k);
        out.push_back(b);
        busy_until = start + 9.5 * bit; // the next start edge comes after the stop bit's centre
    }
    return out;
}

} // namespace pic18::test
