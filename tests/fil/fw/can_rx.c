/* Receives into RXB0 through RXF0/RXM0 (FILTER_ID, MASK; defaults: accept
 * all standard frames) and polls RXB0IF.  Each frame: its identifier's
 * SIDH goes to LATB, D0 to LATC, then RXFUL and RXB0IF are cleared. */
#include "can_node.h"

#ifndef FILTER_ID
#define FILTER_ID 0x000
#endif
#ifndef MASK
#define MASK 0x000
#endif

void main(void) {
    TRISB = 0;
    TRISC = 0;
    can_mode(CAN_MODE_CONFIG);
    can_bit_timing();
    RXF0SIDH = (unsigned char)(FILTER_ID >> 3);
    RXF0SIDL = (unsigned char)((FILTER_ID & 7) << 5);
    RXF1SIDH = (unsigned char)(FILTER_ID >> 3);
    RXF1SIDL = (unsigned char)((FILTER_ID & 7) << 5);
    RXM0SIDH = (unsigned char)(MASK >> 3);
    RXM0SIDL = (unsigned char)((MASK & 7) << 5);
    RXB0CON = 0x00; /* RXM 00: valid frames through the filters */
    can_mode(CAN_MODE_NORMAL);
    while (1) {
        while (!PIR3bits.RXB0IF)
            ;
        LATB = RXB0SIDH;
        LATC = RXB0D0;
        RXB0CONbits.RXFUL = 0;
        PIR3bits.RXB0IF = 0;
    }
}
