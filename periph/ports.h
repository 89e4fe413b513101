// I/O ports A, B and C: TRISx (1 = input), LATx (the output latch) and PORTx
// (reads the pins, writes the latch).  Bit instructions on PORTx therefore
// read-modify-write the pin levels, as on the real part: an input pin's level
// lands in its latch.  RA6 is OSC2 under the HS/HS-PLL oscillator, so port A
// has RA0..RA5 only.
#pragma once

#include "kernel/core.h"
#include "kernel/pin.h"
#include "kernel/sfr_bus.h"

#include <array>
#include <deque>
#include <string>

namespace pic18 {

class Port {
public:
    Port(Core &core, SfrBus &bus, char letter, uint16_t port_addr, uint16_t lat_addr, uint16_t tris_addr,
         uint8_t pins_mask);

    Pin &pin(unsigned bit) { return pins_[bit]; }
    bool has_pin(unsigned bit) const { return bit < 8 && ((mask_ >> bit) & 1); }
    uint8_t latch() const { return bus_.get(lat_addr_); }
    uint8_t tris() const { return bus_.get(tris_addr_); }
    uint8_t levels() const;
    // Pins the A/D configures as analog inputs (PCFG) read 0 in PORTx.
    void set_analog_mask(uint8_t bits) { analog_ = bits; }

private:
    uint8_t read_port(uint16_t addr);
    void write_port(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_latch(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void write_tris(uint16_t addr, uint8_t old_value, uint8_t new_value);
    void update_pins(uint8_t changed);

    Core &core_;
    SfrBus &bus_;
    uint16_t port_addr_, lat_addr_, tris_addr_;
    uint8_t mask_;
    uint8_t analog_ = 0;
    std::deque<Pin> pins_; // stable addresses: listeners keep references
};

class Ports {
public:
    Ports(Core &core, SfrBus &bus);
    Port &port(char letter);
    // "RC0" -> the pin; throws std::invalid_argument for a name the F258 lacks.
    Pin &pin(const std::string &name);

private:
    Port a_, b_, c_;
};

} // namespace pic18
