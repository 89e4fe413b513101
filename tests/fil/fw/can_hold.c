/* A receiver that never reads: RXB0 takes every frame (RXM 11), with
 * RXB0DBEN unless NO_DBEN, so the test sees RXB1 fill or RXB0 overflow. */
#include "can_node.h"

void main(void) {
    can_mode(CAN_MODE_CONFIG);
    can_bit_timing();
#ifdef NO_DBEN
    RXB0CON = 0x60;
#else
    RXB0CON = 0x64;
#endif
    RXB1CON = 0x60;
    can_mode(CAN_MODE_NORMAL);
}
