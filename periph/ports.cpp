#include "periph/ports.h"

#include "pic18/sfr_map.h"

#include <stdexcept>

namespace pic18 {

Port::Port(Core &core, SfrBus &bus, char letter, uint16_t port_addr, uint16_t lat_addr, uint16_t tris_addr,
           uint8_t pins_mask)
    : core_(core), bus_(bus), port_addr_(port_addr), lat_addr_(lat_addr), tris_addr_(tris_addr), mask_(pins_mask) {
    for (unsigned bit = 0; bit < 8; ++bit)
        pins_.emplace_back(std::string("R") + letter + std::to_string(bit));
    // POR: every pin an input; the latch is unknown on the part and reads 0 here.
    bus_.define(this, {
                          {port_addr, 0x00, rw(mask_), rd<&Port::read_port>, wr<&Port::write_port>},
                          {lat_addr, 0x00, rw(mask_), nullptr, wr<&Port::write_latch>},
                          {tris_addr, mask_, rw(mask_), nullptr, wr<&Port::write_tris>},
                      });
}

uint8_t Port::levels() const {
    uint8_t v = 0;
    for (unsigned bit = 0; bit < 8; ++bit)
        if (has_pin(bit) && pins_[bit].level())
            v |= 1u << bit;
    return v;
}

uint8_t Port::read_port(uint16_t) { return levels() & ~analog_; }

void Port::write_port(uint16_t, uint8_t, uint8_t new_value) {
    uint8_t old_latch = latch();
    bus_.set(lat_addr_, new_value);
    update_pins(static_cast<uint8_t>(old_latch ^ new_value));
}

void Port::write_latch(uint16_t, uint8_t old_value, uint8_t new_value) {
    update_pins(static_cast<uint8_t>(old_value ^ new_value));
}

void Port::write_tris(uint16_t, uint8_t old_value, uint8_t new_value) {
    update_pins(static_cast<uint8_t>(old_value ^ new_value));
}

// Only the pins whose latch or direction changed are driven again.
void Port::update_pins(uint8_t changed) {
    uint8_t lat = latch(), tr = tris();
    changed &= mask_;
    for (unsigned bit = 0; changed; ++bit, changed >>= 1)
        if (changed & 1)
            pins_[bit].drive_output(core_.now(), !((tr >> bit) & 1), (lat >> bit) & 1);
}

Ports::Ports(Core &core, SfrBus &bus)
    : a_(core, bus, 'A', sfr::PORTA, sfr::LATA, sfr::TRISA, 0x3F),
      b_(core, bus, 'B', sfr::PORTB, sfr::LATB, sfr::TRISB, 0xFF),
      c_(core, bus, 'C', sfr::PORTC, sfr::LATC, sfr::TRISC, 0xFF) {}

Port &Ports::port(char letter) {
    switch (letter) {
    case 'A': return a_;
    case 'B': return b_;
    case 'C': return c_;
    default: throw std::invalid_argument(std::string("the PIC18F258 has no port ") + letter);
    }
}

Pin &Ports::pin(const std::string &name) {
    if (name.size() == 3 && name[0] == 'R' && name[2] >= '0' && name[2] <= '7' &&
        (name[1] == 'A' || name[1] == 'B' || name[1] == 'C')) {
        Port &p = port(name[1]);
        unsigned bit = static_cast<unsigned>(name[2] - '0');
        if (p.has_pin(bit))
            return p.pin(bit);
    }
    throw std::invalid_argument("unknown pin '" + name + "' (the PIC18F258 has RA0-RA5, RB0-RB7, RC0-RC7)");
}

} // namespace pic18
