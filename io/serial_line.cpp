#include "io/serial_line.h"

#include <cmath>
#include <stdexcept>

namespace pic18 {

std::vector<uint8_t> MemoryStream::bytes() const {
    std::vector<uint8_t> out;
    for (const SerialWord &w : words)
        out.push_back(static_cast<uint8_t>(w.data));
    return out;
}

SerialLine::SerialLine(Mcu &mcu, ByteEndpoint &sink, SerialLineConfig config)
    : mcu_(mcu), sink_(sink), config_(config), rx_pin_(mcu.pin("RC7")), tx_edge_(this, &SerialLine::on_tx_edge),
      rx_sample_(this, &SerialLine::on_rx_sample) {
    if (config_.data_bits != 8 && config_.data_bits != 9)
        throw std::invalid_argument("a serial line carries 8 or 9 data bits");
    // The fastest asynchronous rate of the USART is Fosc/16 (BRGH=1, SPBRG=0).
    if (!(config_.baud >= 0) || config_.baud > mcu.config().fosc_hz / 16)
        throw std::invalid_argument("serial line baud rate must be above 0 and at most Fosc/16");
    rx_pin_.drive_external(mcu_.now(), true); // an idle line is high
    mcu_.pin("RC6").listen([this](uint64_t cycle, bool level) { on_tx_line(cycle, level); });
    mcu_.usart().on_receiver_ready([this] {
        mcu_started_ = true;
        if (!tx_busy_ && !queue_.empty())
            start_frame(mcu_.now());
    });
}

double SerialLine::bit_cycles() const {
    if (config_.baud > 0)
        return mcu_.config().fosc_hz / 4 / config_.baud;
    return static_cast<double>(mcu_.usart().bit_cycles());
}

// Bit boundaries are computed from the frame's start, so rounding to whole
// Tcy never accumulates over a frame.
uint64_t SerialLine::bit_edge(uint64_t start, double bit, unsigned k, double fraction) const {
    return start + static_cast<uint64_t>(std::llround((k + fraction) * bit));
}

SerialLineStats SerialLine::stats() const {
    SerialLineStats s = stats_;
    (mcu_started_ ? s.queued : s.unheard) += queue_.size();
    return s;
}

void SerialLine::send(uint16_t word) {
    if (queue_.size() >= kMaxQueued) {
        ++stats_.dropped;
        return;
    }
    queue_.push_back(static_cast<uint16_t>(word & ((1u << config_.data_bits) - 1)));
    mcu_started_ = mcu_started_ || mcu_.usart().receiving();
    if (!tx_busy_ && mcu_started_)
        start_frame(mcu_.now());
}

// ---- Transmitter: drives RC7 ----

void SerialLine::start_frame(uint64_t at) {
    tx_word_ = queue_.front();
    queue_.pop_front();
    tx_busy_ = true;
    tx_start_ = at;
    tx_bit_ = bit_cycles();
    tx_next_ = 1;
    // The USART looks at a start bit only while receiving.
    stats_.unheard += mcu_.usart().receiving() ? 0 : 1;
    rx_pin_.drive_external(at, false); // start bit
    schedule_next_edge(false);
}

void SerialLine::on_tx_edge(void *self, uint64_t when) { static_cast<SerialLine *>(self)->drive_edge(when); }

// Boundary k of the frame begins data bit k - 1, or the stop bit (k = n + 1),
// or ends the frame (k = n + 2).
bool SerialLine::tx_level(unsigned k) const { return k > config_.data_bits || ((tx_word_ >> (k - 1)) & 1); }

// Only the boundaries where the level changes are events; the frame's end is one.
void SerialLine::schedule_next_edge(bool level) {
    unsigned end = config_.data_bits + 2;
    while (tx_next_ < end && tx_level(tx_next_) == level)
        ++tx_next_;
    mcu_.core().schedule(tx_edge_, bit_edge(tx_start_, tx_bit_, tx_next_, 0));
}

void SerialLine::drive_edge(uint64_t at) {
    if (tx_next_ <= config_.data_bits + 1) {
        bool level = tx_level(tx_next_);
        rx_pin_.drive_external(at, level);
        ++tx_next_;
        schedule_next_edge(level);
        return;
    }
    ++stats_.sent;
    tx_busy_ = false;
    if (!queue_.empty())
        start_frame(at);
}

// ---- Receiver: decodes RC6 ----

void SerialLine::on_tx_line(uint64_t cycle, bool level) {
    if (!rx_busy_)
        line_.forget_before(cycle);
    line_.change(cycle, level);
    if (level || rx_busy_)
        return;
    rx_busy_ = true;
    rx_started_ = false;
    rx_start_ = cycle;
    rx_bit_ = bit_cycles();
    mcu_.core().schedule(rx_sample_, sample_cycle(0));
}

uint64_t SerialLine::sample_cycle(unsigned k) const { return bit_edge(rx_start_, rx_bit_, k, 0.5); }

void SerialLine::on_rx_sample(void *self, uint64_t when) { static_cast<SerialLine *>(self)->sample(when); }

// Two events a word, at the start bit's centre (it may turn out a glitch)
// and at the stop bit's, where the data bits are read from the line's history.
void SerialLine::sample(uint64_t at) {
    unsigned n = config_.data_bits;
    if (!rx_started_) {
        if (line_.before(at)) {
            rx_busy_ = false;
            return;
        }
        rx_started_ = true;
        mcu_.core().schedule(rx_sample_, sample_cycle(n + 1));
        return;
    }
    rx_busy_ = false;
    uint16_t word = 0;
    for (unsigned k = 1; k <= n; ++k)
        word = static_cast<uint16_t>(word | (line_.before(sample_cycle(k)) ? 1u << (k - 1) : 0u));
    bool stop = line_.before(at);
    ++stats_.received;
    stats_.framing_errors += stop ? 0 : 1;
    sink_.received(SerialWord{at, word, !stop});
}

} // namespace pic18
