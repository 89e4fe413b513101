// The master firmware on the bench: the master MCU, the PC at its USART's
// far end (a SerialLine into a MemoryStream), and slave units running the
// slave firmware on one CAN bus at 1 Mbit/s.  Bus nodes: the master 0,
// unit i (SCU id i) node i + 1.  Every frame delivered on the bus is kept
// with its cycle, so a test compares the master's replies byte for byte
// with the packets that crossed the bus.
#pragma once

#include "boards/slave_unit.h"
#include "io/recorder.h"
#include "io/serial_line.h"
#include "mcu/system.h"

#include "protocol.h"
#include "serial_protocol.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pic18::test {

constexpr uint64_t kTcyPerMs = 10000;                         // 40 MHz
constexpr uint64_t kByteTcy = 10 * SERIAL_BIT_TCY;            // 880: 10 bits of 88 Tcy
constexpr uint64_t kFrameTcy = SERIAL_FRAME_BYTES * kByteTcy; // 5 280: a 6-byte message
// The slaves' CAN modules are configured well before this (decisions B15).
constexpr uint64_t kStartCycle = 20 * kTcyPerMs;

using Message = std::array<uint8_t, SERIAL_FRAME_BYTES>;

struct BusFrame {
    uint64_t cycle; // delivery (the frame's valid instant), rounded up to a Tcy
    can::Frame frame;
};

struct MasterBenchConfig {
    int units = 1;                                 // SCU ids 0..units-1
    double pc_baud = 0;                            // 0: the master's own rate, exactly
    std::string master_firmware = MASTER_FIRMWARE; // a variant built by tests/master
};

class MasterBench {
public:
    explicit MasterBench(MasterBenchConfig config = {});
    ~MasterBench();
    MasterBench(const MasterBench &) = delete;
    MasterBench &operator=(const MasterBench &) = delete;

    System &system() { return system_; }
    Mcu &master() { return *master_; }
    Mcu &unit_mcu(int i) { return units_.at(static_cast<std::size_t>(i))->mcu(); }
    can::Bus &bus() { return *system_.can_bus(); }
    static int unit_node(int i) { return i + 1; }
    uint64_t now() const { return system_.now(); }

    // The PC sends `bytes` back to back from now, or after the bytes still
    // queued; returns the cycle at which the last one's stop bit ends.
    uint64_t send(const std::vector<uint8_t> &bytes);
    uint64_t send(const Message &m) { return send(std::vector<uint8_t>(m.begin(), m.end())); }
    // Runs firmwares, bus and plant (1 ms steps, decisions B1) to `cycle`.
    void run_until(uint64_t cycle);
    // Runs until the PC holds `count` bytes, at most to `limit`; false if
    // they did not come.
    bool run_until_received(std::size_t count, uint64_t limit);

    const std::vector<SerialWord> &received() const { return pc_.words; }
    // Reply k: the PC's bytes 6k..6k+5.
    Message reply(std::size_t k) const;
    // The cycle at which reply k's last stop bit ends on RC6.
    uint64_t reply_end(std::size_t k) const;
    const std::vector<BusFrame> &frames() const { return frames_; }
    // Frames delivered at or after `from` with identifier `id`.
    std::vector<BusFrame> frames_with(uint32_t id, uint64_t from = 0) const;
    double pc_bit_cycles() const { return line_->bit_cycles(); }

private:
    MasterBenchConfig config_;
    System system_;
    Mcu *master_ = nullptr;
    std::vector<std::unique_ptr<SlaveUnit>> units_;
    MemoryStream pc_;
    std::unique_ptr<SerialLine> line_;
    std::vector<BusFrame> frames_;
    uint64_t line_free_ = 0; // the last queued byte's stop bit ends
};

// A serial line decoded from a pin's edges at `bit` Tcy per bit (8N1, one
// sample at each bit's centre): what a receiver at the right rate reads.
std::vector<uint8_t> decode_uart(const EdgeRecorder &line, double bit);

} // namespace pic18::test
