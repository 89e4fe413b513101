/* Interrupt-driven echo: the RCIF interrupt moves each byte from RCREG (the
 * read clears RCIF) into a ring; main sends the ring out through TXREG. */
#include <xc.h>

volatile unsigned char ring[16];
volatile unsigned char head, tail;

void __interrupt(high_priority) isr(void) {
    if (PIR1bits.RCIF) {
        ring[head & 15] = RCREG;
        head++;
    }
}

void main(void) {
    SPBRG = 21;
    TXSTA = 0x24; /* TXEN, BRGH */
    RCSTA = 0x90; /* SPEN, CREN */
    PIE1bits.RCIE = 1;
    INTCONbits.PEIE = 1;
    INTCONbits.GIE = 1;
    while (1) {
        while (head == tail)
            ;
        while (!PIR1bits.TXIF)
            ;
        TXREG = ring[tail & 15];
        tail++;
    }
}
