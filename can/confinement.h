// Fault confinement (ISO 11898-1 / Bosch 2.0 Part B §8): the transmit and
// receive error counters and the state they put a node in.
#pragma once

#include "can/controller.h"

namespace can {

class ErrorCounters {
public:
    const Counters &counters() const { return c_; }
    ErrorState state() const { return c_.state; }
    bool bus_off() const { return c_.state == ErrorState::BusOff; }
    bool passive() const { return c_.state == ErrorState::Passive; }

    // Each returns true if the state (Active/Warning/Passive/BusOff) changed.
    bool transmit_error();       // rules 3, 4, 6: TEC += 8
    bool receive_error();        // rule 1: REC += 1
    bool receive_error_severe(); // rules 2, 5, 6: REC += 8
    bool transmit_success();     // rule 7: TEC -= 1
    bool receive_success();      // rule 8: REC -= 1, or to 127 from above 127
    bool recover_from_bus_off(); // rule 12: both counters 0

private:
    bool update();
    Counters c_;
};

} // namespace can
