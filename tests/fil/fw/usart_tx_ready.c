/* Waits for TXIF, which setting TXEN has already set, then raises RC0: the
 * wait loop is entered with its exit condition true. */
#include <xc.h>

void main(void) {
    TRISCbits.TRISC0 = 0;
    SPBRG = 21;
    TXSTA = 0x24; /* TXEN, BRGH */
    RCSTA = 0x80; /* SPEN */
    while (!PIR1bits.TXIF)
        ;
    LATCbits.LATC0 = 1;
    while (1)
        ;
}
