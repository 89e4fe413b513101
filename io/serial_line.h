// The far end of the USART's wires: another UART at its own baud rate,
// modelled bit by bit.  Its transmitter drives RC7 with start, data and stop
// bits timed in simulated cycles at ITS baud; the MCU's receiver samples that
// waveform at the MCU's own bit timing.  Its receiver decodes RC6 at its own
// baud, one sample at the centre of each bit (read from the line's history
// when the stop bit's comes, so a word costs two events).  So a baud mismatch corrupts
// both directions the way it does on a real line.  Words it decodes go to a
// ByteEndpoint: an in-memory stream for tests, a pseudo-terminal for the
// runner (usart_pty.h).
#pragma once

#include "kernel/line_history.h"
#include "mcu/mcu.h"

#include <cstdint>
#include <deque>
#include <vector>

namespace pic18 {

struct SerialWord {
    uint64_t cycle;     // the sampling cycle of the stop bit
    uint16_t data;      // 8 or 9 bits
    bool framing_error; // the stop bit read 0
};

class ByteEndpoint {
public:
    virtual ~ByteEndpoint() = default;
    // A word the far end decoded from the TX line.
    virtual void received(const SerialWord &w) = 0;
};

// Keeps what the far end received, for tests.
class MemoryStream : public ByteEndpoint {
public:
    void received(const SerialWord &w) override { words.push_back(w); }
    std::vector<uint8_t> bytes() const;
    std::vector<SerialWord> words;
};

struct SerialLineConfig {
    double baud = 0;        // 0: whatever rate the firmware set (SPBRG, BRGH), exactly
    unsigned data_bits = 8; // 8 or 9
};

struct SerialLineStats {
    uint64_t sent = 0, received = 0, framing_errors = 0;
    uint64_t dropped = 0; // words to send that found the queue full: lost
    // Words the MCU never read because its receiver was off: sent while
    // SPEN or CREN was clear (or OERR had stopped it), or still waiting for
    // the receiver's first enabling.
    uint64_t unheard = 0;
    uint64_t queued = 0; // words waiting behind the one on the line
};

class SerialLine {
public:
    // Words waiting to be sent, at most: a host's serial driver holds as
    // much (docs/decisions.md, L7); more are dropped and counted.
    static constexpr std::size_t kMaxQueued = 4096;

    // Throws std::invalid_argument for a baud the line cannot carry.
    SerialLine(Mcu &mcu, ByteEndpoint &sink, SerialLineConfig config = {});

    // Queue a word; its frame starts at the current cycle at the earliest,
    // right after the frames queued before it, and not before the MCU's
    // receiver has first been enabled (the far end waits for the board to
    // start; later, it sends whether the MCU listens or not).  With
    // kMaxQueued words waiting, the word is dropped.
    void send(uint16_t word);
    // As of now: the words waiting count as queued, or as unheard while the
    // receiver has never been enabled.
    SerialLineStats stats() const;
    // Tcy per bit the far end uses now.
    double bit_cycles() const;

private:
    void start_frame(uint64_t at);
    bool tx_level(unsigned k) const;
    void schedule_next_edge(bool level);
    void drive_edge(uint64_t at);
    void on_tx_line(uint64_t cycle, bool level);
    uint64_t sample_cycle(unsigned k) const;
    void sample(uint64_t at);
    uint64_t bit_edge(uint64_t start, double bit, unsigned k, double fraction) const;
    static void on_tx_edge(void *self, uint64_t when);
    static void on_rx_sample(void *self, uint64_t when);

    Mcu &mcu_;
    ByteEndpoint &sink_;
    SerialLineConfig config_;
    Pin &rx_pin_; // the MCU's RX: the far end drives it
    Event tx_edge_, rx_sample_;
    SerialLineStats stats_;

    std::deque<uint16_t> queue_;
    bool mcu_started_ = false; // its receiver has been enabled once
    bool tx_busy_ = false;
    uint16_t tx_word_ = 0;
    uint64_t tx_start_ = 0;
    double tx_bit_ = 0;
    unsigned tx_next_ = 0; // next bit boundary of the frame: 1..data bits+2

    bool rx_busy_ = false;
    bool rx_started_ = false; // the start bit read 0
    uint64_t rx_start_ = 0;
    double rx_bit_ = 0;
    LineHistory line_; // RC6 since the word began
};

} // namespace pic18
