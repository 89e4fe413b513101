/* Shared CAN set-up of the test firmwares: configuration mode, 1 Mbit/s at
 * 40 MHz (BRP=1: TQ = 2(1+1)/40 MHz = 100 ns; 10 TQ = sync 1 + PRSEG 3 +
 * SEG1PH 3 + SEG2PH 3, sample point at 7 TQ; SJW 1), then the mode asked
 * for.  CAN_BRP picks another TQ: 3 gives 200 ns, 2 us bits, 500 kbit/s. */
#include <xc.h>

#define CAN_MODE_NORMAL 0x00
#define CAN_MODE_CONFIG 0x80

static void can_mode(unsigned char mode) {
    CANCON = mode;
    while ((CANSTAT & 0xE0) != mode)
        ;
}

#ifndef CAN_BRP
#define CAN_BRP 1
#endif

static void can_bit_timing(void) {
    BRGCON1 = CAN_BRP;                 /* SJW 1 TQ, BRP */
    BRGCON2 = 0x80 | (2 << 3) | 2;     /* SEG2PHTS, SEG1PH 3 TQ, PRSEG 3 TQ */
    BRGCON3 = 0x02;                    /* SEG2PH 3 TQ */
}
