/* Shared CAN set-up of the test firmwares: configuration mode, 1 Mbit/s at
 * 40 MHz (BRP=1: TQ = 2(1+1)/40 MHz = 100 ns; 10 TQ = sync 1 + PRSEG 3 +
 * SEG1PH 3 + SEG2PH 3; SJW 1), then the mode asked for. */
#include <xc.h>

#define CAN_MODE_NORMAL 0x00
#define CAN_MODE_CONFIG 0x80

static void can_mode(unsigned char mode) {
    CANCON = mode;
    while ((CANSTAT & 0xE0) != mode)
        ;
}

static void can_bit_timing(void) {
    BRGCON1 = 0x01;                    /* SJW 1 TQ, BRP 1 */
    BRGCON2 = 0x80 | (2 << 3) | 2;     /* SEG2PHTS, SEG1PH 3 TQ, PRSEG 3 TQ */
    BRGCON3 = 0x02;                    /* SEG2PH 3 TQ */
}
