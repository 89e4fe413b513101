#include "periph/usart.h"

#include "pic18/sfr_map.h"

namespace pic18 {

namespace b = pic18::bits;

Usart::Usart(Core &core, SfrBus &bus, InterruptController &irq, Pin &tx, Pin &rx)
    : core_(core), bus_(bus), irq_(irq), tx_(tx), txif_(this, &Usart::on_txif), load_(this, &Usart::on_load),
      tx_bit_(this, &Usart::on_shift_clock), sample_(this, &Usart::on_sample) {
    // TXSTA resets with TRMT set (TSR empty); TRMT, FERR, OERR and RX9D are
    // read-only, RCREG is written only by the receiver.
    bus_.define(this, {
                          {sfr::TXSTA, 0x02, rw(0xF5), nullptr, wr<&Usart::write_txsta>},
                          {sfr::RCSTA, 0x00, rw(0xF8), nullptr, wr<&Usart::write_rcsta>},
                          {sfr::TXREG, 0x00, rw(0xFF), nullptr, wr<&Usart::write_txreg>},
                          {sfr::RCREG, 0x00, read_only, rd<&Usart::read_rcreg>, nullptr, false},
                          {sfr::SPBRG, 0x00, rw(0xFF), nullptr, wr<&Usart::write_spbrg>},
                      });
    rx.listen([this](uint64_t cycle, bool level) { on_rx_line(cycle, level); });
}

uint64_t Usart::bit_cycles() const {
    uint64_t per_count = bus_.bit(sfr::TXSTA, b::TXSTA::BRGH) ? 4 : 16;
    return per_count * (bus_.get(sfr::SPBRG) + 1u);
}

bool Usart::receiving() const {
    return bus_.bit(sfr::RCSTA, b::RCSTA::SPEN) && bus_.bit(sfr::RCSTA, b::RCSTA::CREN) &&
           !bus_.bit(sfr::RCSTA, b::RCSTA::OERR);
}

// TXIF and RCIF are status flags: set while the condition holds, so setting
// one already set is not a lost interrupt.
void Usart::set_status(Irq flag, bool on) {
    if (!on)
        irq_.clear(flag);
    else if (!irq_.flag(flag))
        irq_.raise(flag);
}

void Usart::stop(const std::string &why) {
    if (fault_.empty())
        fault_ = why;
    core_.note_fault();
}

// ---- Registers ----

void Usart::write_txsta(uint16_t, uint8_t old_value, uint8_t new_value) {
    if ((new_value >> b::TXSTA::SYNC) & 1)
        stop("synchronous USART mode (TXSTA.SYNC=1) is not modelled");
    bool was_on = (old_value >> b::TXSTA::TXEN) & 1, on = (new_value >> b::TXSTA::TXEN) & 1;
    if (was_on && !on)
        reset_transmitter();
    if (!was_on && on) {
        if (!txreg_full_)
            set_status(Irq::TX, true);
        else if (tx_enabled())
            schedule_load(core_.now() + 1);
    }
}

void Usart::write_rcsta(uint16_t, uint8_t old_value, uint8_t new_value) {
    auto has = [](uint8_t v, unsigned bit) { return ((v >> bit) & 1) != 0; };
    bool was_ready =
        has(old_value, b::RCSTA::SPEN) && has(old_value, b::RCSTA::CREN) && !has(old_value, b::RCSTA::OERR);
    bool spen_was = has(old_value, b::RCSTA::SPEN), spen = has(new_value, b::RCSTA::SPEN);
    if (spen_was && !spen) { // clearing SPEN resets the USART and frees RC6
        reset_receiver();
        fifo_.clear();
        show_fifo_head();
        set_status(Irq::RC, false);
        reset_transmitter();
        bus_.set_bit(sfr::RCSTA, b::RCSTA::OERR, false);
        tx_.drive_peripheral(core_.now(), std::nullopt);
    }
    if (!spen_was && spen) {
        tx_.drive_peripheral(core_.now(), tx_level_);
        if (txreg_full_ && tx_enabled())
            schedule_load(core_.now() + 1);
    }
    if (has(old_value, b::RCSTA::CREN) && !has(new_value, b::RCSTA::CREN)) {
        bus_.set_bit(sfr::RCSTA, b::RCSTA::OERR, false);
        reset_receiver();
    }
    if (!was_ready && receiving() && ready_listener_)
        ready_listener_();
}

// TXREG holds the byte from the write on, but TXIF is not cleared at once:
// it becomes valid in the second instruction cycle after the load (U3).  An
// empty TSR takes the byte one Tcy after that (U12).
void Usart::write_txreg(uint16_t, uint8_t, uint8_t) {
    txreg_full_ = true;
    if (!txif_.armed())
        core_.schedule(txif_, core_.now() + 2);
    if (tx_enabled() && !tsr_full_ && !load_.armed())
        schedule_load(core_.now() + 3);
}

// Writing SPBRG resets the BRG timer: it counts from the next Tcy, and the
// frame in progress continues at the new shift clocks.
void Usart::write_spbrg(uint16_t, uint8_t, uint8_t) {
    brg_start_ = core_.now() + 1;
    if (tx_bit_.armed())
        core_.schedule(tx_bit_, next_shift_clock(brg_start_));
}

// Reading RCREG takes the oldest word; FERR and RX9D then show the next one,
// which is why firmware reads RCSTA first.  An empty FIFO reads the last word.
uint8_t Usart::read_rcreg(uint16_t) {
    if (fifo_.empty())
        return bus_.get(sfr::RCREG);
    Word w = fifo_.front();
    fifo_.pop_front();
    bus_.set(sfr::RCREG, static_cast<uint8_t>(w.data));
    show_fifo_head();
    if (fifo_.empty())
        set_status(Irq::RC, false);
    return static_cast<uint8_t>(w.data);
}

// ---- Baud rate generator and transmitter ----

// The first shift clock at or after `from`: one every bit from brg_start_.
uint64_t Usart::next_shift_clock(uint64_t from) const {
    uint64_t bit = bit_cycles();
    uint64_t bits = from > brg_start_ ? (from - brg_start_ + bit - 1) / bit : 1;
    return brg_start_ + bits * bit;
}

bool Usart::tx_enabled() const { return bus_.bit(sfr::RCSTA, b::RCSTA::SPEN) && bus_.bit(sfr::TXSTA, b::TXSTA::TXEN); }

// TXIF catches up with TXREG, which the TSR may have emptied meanwhile.
void Usart::on_txif(void *self, uint64_t) {
    auto *u = static_cast<Usart *>(self);
    u->set_status(Irq::TX, !u->txreg_full_);
}

void Usart::schedule_load(uint64_t at) { core_.schedule(load_, at); }

void Usart::on_load(void *self, uint64_t when) {
    auto *u = static_cast<Usart *>(self);
    if (u->txreg_full_ && u->tx_enabled() && !u->tsr_full_)
        u->load_tsr(when);
}

// TXREG -> TSR: TXIF rises (TXREG empty again), TRMT falls; the start bit
// waits for the BRG's next shift clock, which may be this very Tcy.
void Usart::load_tsr(uint64_t at) {
    bool nine = bus_.bit(sfr::TXSTA, b::TXSTA::TX9);
    tsr_ = static_cast<uint16_t>(bus_.get(sfr::TXREG) | (nine && bus_.bit(sfr::TXSTA, b::TXSTA::TX9D) ? 0x100 : 0));
    tx_data_bits_ = nine ? 9 : 8;
    txreg_full_ = false;
    tsr_full_ = true;
    set_status(Irq::TX, true);
    bus_.set_bit(sfr::TXSTA, b::TXSTA::TRMT, false);
    tx_next_ = 0;
    core_.schedule(tx_bit_, next_shift_clock(at));
}

void Usart::on_shift_clock(void *self, uint64_t when) { static_cast<Usart *>(self)->shift_clock(when); }

// One event per shift clock of a frame.  The TSR is empty once its stop bit
// has been sent; a waiting TXREG then goes straight into it, and its start
// bit begins at this same shift clock: back-to-back frames leave no gap.
void Usart::shift_clock(uint64_t at) {
    if (tx_next_ <= tx_data_bits_ + 1) {
        bool level = tx_next_ > tx_data_bits_ || (tx_next_ > 0 && ((tsr_ >> (tx_next_ - 1)) & 1));
        drive_tx(level);
        ++tx_next_;
        core_.schedule(tx_bit_, next_shift_clock(at + 1));
        return;
    }
    ++stats_.sent;
    tsr_full_ = false;
    if (txreg_full_ && tx_enabled())
        load_tsr(at);
    else
        bus_.set_bit(sfr::TXSTA, b::TXSTA::TRMT, true);
}

void Usart::reset_transmitter() {
    core_.cancel(load_);
    core_.cancel(tx_bit_);
    tsr_full_ = false;
    bus_.set_bit(sfr::TXSTA, b::TXSTA::TRMT, true);
    drive_tx(true);
}

void Usart::drive_tx(bool level) {
    tx_level_ = level;
    if (bus_.bit(sfr::RCSTA, b::RCSTA::SPEN))
        tx_.drive_peripheral(core_.now(), level);
}

// ---- Receiver ----

void Usart::on_rx_line(uint64_t cycle, bool level) {
    if (!rx_busy_)
        line_.forget_before(cycle);
    line_.change(cycle, level);
    if (level || rx_busy_ || !receiving())
        return;
    rx_busy_ = true;
    rx_started_ = false;
    rx_start_ = cycle;
    rx_tick_q_ = (bus_.bit(sfr::TXSTA, b::TXSTA::BRGH) ? 1u : 4u) * (bus_.get(sfr::SPBRG) + 1u);
    rx_data_bits_ = bus_.bit(sfr::RCSTA, b::RCSTA::RX9) ? 9 : 8;
    core_.schedule(sample_, sample_cycle(0, 2));
}

// Samples fall on the x16 clock: Fosc clocks counted from the start edge,
// rounded up to the Tcy that sees them.
uint64_t Usart::sample_cycle(unsigned bit, unsigned sample) const {
    uint64_t q = (16ull * bit + kFirstSample + sample) * rx_tick_q_;
    return rx_start_ + (q + 3) / 4;
}

// The majority of a bit's three samples, read from the line's history.
bool Usart::bit_value(unsigned bit) const {
    unsigned ones = 0;
    for (unsigned sample = 0; sample < 3; ++sample)
        ones += line_.before(sample_cycle(bit, sample)) ? 1 : 0;
    return ones >= 2;
}

// Two events a frame, at the last sample of the start bit (which may turn
// out a glitch) and of the stop bit; the data bits are read at the second.
void Usart::on_sample(void *self, uint64_t) {
    auto *u = static_cast<Usart *>(self);
    if (u->rx_started_) {
        u->finish_frame();
    } else if (u->bit_value(0)) {
        u->rx_busy_ = false;
    } else {
        u->rx_started_ = true;
        u->core_.schedule(u->sample_, u->sample_cycle(u->rx_data_bits_ + 1, 2));
    }
}

// After the stop bit: RSR -> FIFO, or an overrun if both places are taken.
// With ADDEN in 9-bit mode only words with bit 8 set (addresses) are kept.
void Usart::finish_frame() {
    rx_busy_ = false;
    uint16_t rsr = 0;
    for (unsigned bit = 1; bit <= rx_data_bits_; ++bit)
        rsr = static_cast<uint16_t>(rsr | (bit_value(bit) ? 1u << (bit - 1) : 0u));
    bool stop = bit_value(rx_data_bits_ + 1);
    if (!stop)
        ++stats_.framing_errors;
    bool nine = rx_data_bits_ == 9;
    if (nine && bus_.bit(sfr::RCSTA, b::RCSTA::ADDEN) && !(rsr & 0x100))
        return;
    if (fifo_.size() == kFifoDepth) {
        bus_.set_bit(sfr::RCSTA, b::RCSTA::OERR, true);
        ++stats_.overruns;
        return;
    }
    fifo_.push_back(Word{rsr, !stop});
    ++stats_.received;
    show_fifo_head();
    set_status(Irq::RC, true);
}

void Usart::show_fifo_head() {
    bool ferr = !fifo_.empty() && fifo_.front().ferr;
    bool rx9d = !fifo_.empty() && (fifo_.front().data & 0x100);
    bus_.set_bit(sfr::RCSTA, b::RCSTA::FERR, ferr);
    bus_.set_bit(sfr::RCSTA, b::RCSTA::RX9D, rx9d);
}

void Usart::reset_receiver() {
    core_.cancel(sample_);
    rx_busy_ = false;
}

} // namespace pic18
