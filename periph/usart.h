// USART (datasheet chapter "Addressable Universal Synchronous Asynchronous
// Receiver Transmitter"), asynchronous mode only; synchronous mode (SYNC=1)
// is not modelled and stops the run with an error.
//
// Baud rate generator: a free-running timer that writing SPBRG resets; one
// bit lasts 16(SPBRG+1) Tcy with BRGH=0 and 4(SPBRG+1) Tcy with BRGH=1
// (Fosc/(64(X+1)) and Fosc/(16(X+1))), and its shift clock comes every bit
// from the Tcy after the last SPBRG write.
// Transmitter: TXIF falls in the second Tcy after a TXREG write; an empty
// TSR takes the byte one Tcy later (TXIF rises, TRMT falls), a busy one
// when its stop bit ends; every bit of the frame (start, 8 or 9 data bits
// LSB first, stop) begins at a shift clock and drives RC6 while SPEN.
// Receiver: a falling edge on RC7 starts a frame; each bit is the majority of
// three samples at the 7th, 8th and 9th sixteenth of the bit; after the stop
// bit the word enters a two-deep FIFO (RCREG) with its FERR and RX9D, or,
// if the FIFO is full, sets OERR, which stops reception until CREN is
// cleared.  Nothing ticks: a frame sent is an event a bit, a frame received
// two events, the samples read from RC7's history.
#pragma once

#include "kernel/core.h"
#include "kernel/line_history.h"
#include "kernel/pin.h"
#include "kernel/sfr_bus.h"
#include "periph/interrupts.h"

#include <deque>
#include <functional>
#include <string>

namespace pic18 {

struct UsartStats {
    uint64_t sent = 0;           // frames whose stop bit TX completed
    uint64_t received = 0;       // words that entered the RCREG FIFO
    uint64_t framing_errors = 0; // received frames whose stop bit was 0
    uint64_t overruns = 0;       // words lost because the FIFO was full (OERR set)
};

class Usart {
public:
    static constexpr unsigned kFifoDepth = 2;
    // Sixteenths of a bit at which the receiver takes its three samples.
    static constexpr unsigned kFirstSample = 7;

    Usart(Core &core, SfrBus &bus, InterruptController &irq, Pin &tx, Pin &rx);

    // Tcy per bit from SPBRG and BRGH (asynchronous mode).
    uint64_t bit_cycles() const;
    // SPEN and CREN set and no overrun: a frame on RC7 would be received.
    bool receiving() const;
    // Called when the receiver becomes ready to receive (a far end that
    // waits for the board to start listens here; one listener per USART).
    void on_receiver_ready(std::function<void()> f) { ready_listener_ = std::move(f); }
    const UsartStats &stats() const { return stats_; }
    // The reason the run must stop (synchronous mode), or empty.
    const std::string &fault() const { return fault_; }

private:
    struct Word {
        uint16_t data; // 8 or 9 bits
        bool ferr;
    };

    void write_txsta(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_rcsta(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_txreg(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_spbrg(uint16_t addr, uint8_t old_value, uint8_t new_value);
    uint8_t read_rcreg(uint16_t addr);

    // Baud rate generator and transmitter.
    uint64_t next_shift_clock(uint64_t from) const;
    bool tx_enabled() const;
    void schedule_load(uint64_t at);
    void load_tsr(uint64_t at);
    void shift_clock(uint64_t at);
    void reset_transmitter();
    void drive_tx(bool level);
    static void on_txif(void *self, uint64_t when);
    static void on_load(void *self, uint64_t when);
    static void on_shift_clock(void *self, uint64_t when);

    // Receiver.
    void on_rx_line(uint64_t cycle, bool level);
    uint64_t sample_cycle(unsigned bit, unsigned sample) const;
    bool bit_value(unsigned bit) const;
    void finish_frame();
    void show_fifo_head();
    void reset_receiver();
    static void on_sample(void *self, uint64_t when);

    void set_status(Irq flag, bool on);
    void stop(const std::string &why);

    Core &core_;
    SfrBus &bus_;
    InterruptController &irq_;
    Pin &tx_;
    Event txif_, load_, tx_bit_, sample_;

    uint64_t brg_start_ = 0; // the Tcy the BRG started counting (after the last SPBRG write)
    bool txreg_full_ = false;
    bool tsr_full_ = false;
    uint16_t tsr_ = 0; // the frame's data bits, shifted out LSB first
    unsigned tx_data_bits_ = 0;
    unsigned tx_next_ = 0; // bit to drive at the next shift clock: 0 start, data bits, stop, then end
    bool tx_level_ = true; // the line idles high

    bool rx_busy_ = false;
    bool rx_started_ = false; // the start bit read 0
    uint64_t rx_start_ = 0;   // cycle of the start bit's falling edge
    uint64_t rx_tick_q_ = 0;  // one sixteenth of a bit, in Fosc clocks
    unsigned rx_data_bits_ = 0;
    LineHistory line_; // RC7 since the frame began
    std::deque<Word> fifo_;

    UsartStats stats_;
    std::function<void()> ready_listener_;
    std::string fault_;
};

} // namespace pic18
