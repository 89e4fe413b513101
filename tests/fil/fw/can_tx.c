/* Sends N_FRAMES standard frames from TXB0, identifiers CAN_ID, CAN_ID+1, ...,
 * CAN_DLC bytes DE AD BE EF CA FE BA BE with D0 replaced by the frame's number
 * from the second frame on, each after the previous one's TXREQ cleared
 * (without a receiver it never does).  LATC counts completed frames. */
#include "can_node.h"

#ifndef CAN_ID
#define CAN_ID 0x123
#endif
#ifndef CAN_DLC
#define CAN_DLC 8
#endif
#ifndef N_FRAMES
#define N_FRAMES 1
#endif

void main(void) {
    unsigned char k;
    TRISC = 0;
    LATC = 0;
    can_mode(CAN_MODE_CONFIG);
    can_bit_timing();
    can_mode(CAN_MODE_NORMAL);
    TXB0DLC = CAN_DLC;
    TXB0D0 = 0xDE;
    TXB0D1 = 0xAD;
    TXB0D2 = 0xBE;
    TXB0D3 = 0xEF;
    TXB0D4 = 0xCA;
    TXB0D5 = 0xFE;
    TXB0D6 = 0xBA;
    TXB0D7 = 0xBE;
    for (k = 0; k < N_FRAMES; k++) {
        TXB0SIDH = (unsigned char)((CAN_ID + k) >> 3);
        TXB0SIDL = (unsigned char)(((CAN_ID + k) & 7) << 5);
        if (k)
            TXB0D0 = k;
        TXB0CONbits.TXREQ = 1;
        while (TXB0CONbits.TXREQ)
            ;
        LATC = k + 1;
    }
}
