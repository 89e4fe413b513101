// The CAN module (datasheet chapter "CAN Module", the legacy PIC18FXX8 CAN):
// one node on a can::Bus, seen by firmware through its registers.
//
// Modes: REQOP in CANCON requests configuration, normal, loopback,
// listen-only or disable; OPMODE in CANSTAT follows once this node has no
// frame on the bus.  Three transmit buffers TXB0..TXB2 (TXREQ, TXPRI, TXABT,
// TXLARB, TXERR), two receive buffers RXB0/RXB1 behind acceptance filters
// RXF0..RXF5 and masks RXM0/RXM1, RXB0DBEN rolling RXB0's messages over into
// RXB1, FILHIT, overflow flags.  The selected buffer (WIN) appears at
// 0xF60-0xF6D; ICODE names the highest-priority enabled interrupt.  BRGCON1-3
// give the bit time; TXERRCNT/RXERRCNT and COMSTAT show the bus's fault
// confinement for this node; PIR3 gets RXBnIF, TXBnIF, ERRIF and IRXIF.
//
// The protocol itself (arbitration, stuffing, ACK, error frames, counters)
// is the bus's: this class is its can::Controller.  The bus posts what it
// has for this node to its inbox as soon as it knows it, and the module
// applies each report at the first cycle at or after its bus time, an event
// on its own core: the bus's reports do not end lock-step windows (C23).
#pragma once

#include "can/bus.h"
#include "can/controller.h"
#include "kernel/core.h"
#include "kernel/sfr_bus.h"
#include "periph/interrupts.h"

#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace pic18 {

struct CanStats {
    uint64_t sent = 0;      // frames a TX buffer completed (loopback included)
    uint64_t received = 0;  // frames loaded into RXB0 or RXB1
    uint64_t overflows = 0; // accepted frames lost because their buffer was full
    uint64_t errors = 0;    // errors the bus reported to this node
    uint64_t lost_arbitration = 0;
};

class CanModule : public can::Controller, private can::Inbox {
public:
    // OPMODE/REQOP codes.
    enum class Mode : uint8_t { Normal = 0, Disable = 1, Loopback = 2, ListenOnly = 3, Config = 4 };
    // The buffers, numbered by their WIN/ICODE code.
    enum Buffer : uint8_t { TXB2 = 2, TXB1 = 3, TXB0 = 4, RXB1 = 5, RXB0 = 6 };
    static constexpr int kBufferBytes = 14; // CON, SIDH, SIDL, EIDH, EIDL, DLC, D0..D7

    CanModule(Core &core, SfrBus &bus, InterruptController &irq, uint64_t tcy_ps);

    // This node joins `bus`; returns its node number.
    int attach(can::Bus &bus);
    bool attached() const { return can_bus_ != nullptr; }
    // The bit time BRGCON1-3 give, in picoseconds: (1 + PRSEG + SEG1PH +
    // SEG2PH) TQ with TQ = 2(BRP+1)/Fosc.
    uint64_t bit_ps() const;
    // This node's error counters as of now (the last report applied).
    const can::Counters &counters() const { return counters_; }
    const CanStats &stats() const { return stats_; }
    // The reason the run must stop (a setting the model does not cover), or empty.
    const std::string &fault() const { return fault_; }

    uint64_t to_ns(uint64_t cycle) const { return cycle * tcy_ps_ / 1000; }
    // The first cycle at or after bus time `ns`.
    uint64_t to_cycle(uint64_t ns) const { return (ns * 1000 + tcy_ps_ - 1) / tcy_ps_; }

    // can::Controller
    std::optional<can::Frame> next_frame(uint64_t now) override;
    bool more_to_send() const override;
    void on_arbitration_lost(uint64_t when) override;
    void on_error(uint64_t when, can::ErrorType type, bool transmitting) override;
    void on_transmitted(uint64_t when, const can::Frame &f) override;
    void on_received(uint64_t when, const can::Frame &f) override;
    void on_state(uint64_t when, const can::Counters &c) override;
    // Off the bus's protocol in every mode but normal (decisions M15).
    bool silent(uint64_t when) const override;
    // The node timing BRGCON1-3 give: the bit, the sample point at the end
    // of phase segment 1, and SJW.  Empty (and the run stopped) if TQ is not
    // a whole number of nanoseconds.
    std::optional<can::NodeTiming> timing();

private:
    using Bytes = std::array<uint8_t, kBufferBytes>;
    struct Request {
        bool pending = false;
        bool abort = false;   // requested while the frame was on the bus
        uint64_t from_ns = 0; // TXREQ's instant
        can::Frame frame;
    };

    // Registers.
    void write_cancon(uint16_t addr, uint8_t old_value, uint8_t new_value);
    uint8_t read_canstat(uint16_t addr);
    uint8_t config_only(uint16_t addr, uint8_t old_value, uint8_t new_value);
    uint8_t read_tec(uint16_t addr);
    uint8_t read_rec(uint16_t addr);
    uint8_t read_buffer_reg(uint16_t addr);
    void write_buffer_reg(uint16_t addr, uint8_t old_value, uint8_t new_value);
    Buffer buffer_at(uint16_t addr) const;
    Buffer window() const;
    uint8_t icode() const;
    void write_buffer(Buffer b, int offset, uint8_t value);
    void write_txcon(Buffer b, uint8_t value);

    // Modes.
    void request_mode(Mode m);
    void enter_mode(Mode m);
    void apply_timing();
    bool on_bus() const;

    // Transmission.
    static bool is_tx(Buffer b) { return b == TXB0 || b == TXB1 || b == TXB2; }
    static int tx_index(Buffer b) { return TXB0 - b; } // TXB0 0, TXB1 1, TXB2 2
    static Buffer tx_buffer(int i) { return static_cast<Buffer>(TXB0 - i); }
    std::optional<can::Frame> frame_of(Buffer b);
    int next_pending(uint64_t by_ns) const;
    void offer_pending();
    void abort(int i);
    void end_attempt();
    void complete(int i);
    void start_loopback(int i);
    void start_next_loopback();
    static void on_loopback(void *self, uint64_t when);

    // Reception.
    bool matches(int filter, int mask, const can::Frame &f) const;
    std::optional<int> accepting_filter(Buffer b, const can::Frame &f) const;
    void receive(const can::Frame &f);
    void load(Buffer b, const can::Frame &f, uint8_t filhit);
    void overflow(unsigned comstat_bit);

    void set_comstat(const can::Counters &c);
    void stop(const std::string &why);

    // can::Inbox
    void post(const can::Report &r) override;
    static void on_report(void *self, uint64_t when);

    Core &core_;
    SfrBus &bus_;
    InterruptController &irq_;
    uint64_t tcy_ps_;
    Event loopback_;
    Event report_; // at the cycle of the first report in inbox_
    can::Bus *can_bus_ = nullptr;
    int node_ = -1;
    // The buffers' bytes live here, not in SfrBus storage (RXB0 and the
    // window share 0xF60-0xF6D): SfrBus::get() there is not their value.
    std::array<Bytes, 7> buffers_{}; // by Buffer code
    std::array<Request, 3> tx_{};    // by TX index
    int in_flight_ = -1;             // the TX index whose frame the bus took, or -1
    int looping_ = -1;               // the TX index loopback is sending, or -1
    Mode opmode_ = Mode::Config;
    // Mode changes the bus has not passed yet, as (from ns, mode), so it
    // reads each bit's mode even when the MCU ran ahead of it.
    std::vector<std::pair<uint64_t, Mode>> modes_{{0, Mode::Config}};
    std::optional<Mode> requested_;
    // Reports posted and not yet applied, in the bus's order, and the
    // counters the last applied one carried.
    std::deque<can::Report> inbox_;
    can::Counters counters_;
    CanStats stats_;
    std::string fault_;
};

} // namespace pic18
