/* Interrupt-driven reception with RXB0DBEN, enabled only after HOLD_OFF
 * loop turns (so that frames wait in both buffers first): the ISR copies CANSTAT's ICODE
 * into CANCON's WIN to map the interrupting buffer at 0xF60 (as Microchip's
 * examples do), stores ICODE to LATB and the buffer's D0 to LATC, releases
 * the buffer and clears its flag. */
#include "can_node.h"

#ifndef HOLD_OFF
#define HOLD_OFF 0
#endif

void __interrupt(high_priority) isr(void) {
    unsigned char code = CANSTAT & 0x0E;
    CANCON = (CANCON & 0xF1) | code; /* WIN = ICODE */
    LATB = code;
    LATC = RXB0D0; /* the mapped buffer's D0 */
    RXB0CONbits.RXFUL = 0;
    CANCON = CANCON & 0xF1;
    if (code == 0x0C)
        PIR3bits.RXB0IF = 0;
    else
        PIR3bits.RXB1IF = 0;
}

void main(void) {
    TRISB = 0;
    TRISC = 0;
    can_mode(CAN_MODE_CONFIG);
    can_bit_timing();
    RXB0CON = 0x64; /* RXM 11, RXB0DBEN */
    RXB1CON = 0x60;
    can_mode(CAN_MODE_NORMAL);
    for (volatile unsigned int d = 0; d < HOLD_OFF; d++)
        ;
    PIE3 = 0x03; /* RXB0IE, RXB1IE */
    INTCONbits.PEIE = 1;
    INTCONbits.GIE = 1;
    while (1)
        ;
}
