/* Overrun: the firmware reads nothing until OERR is set, then sends back the
 * two words the FIFO kept, waits for RB0 (the test's go-ahead), reports with
 * 'Y' or 'N' whether anything arrived meanwhile, toggles CREN to restart
 * reception and echoes from then on.  RC0 rises when OERR is seen. */
#include <xc.h>

static void put(unsigned char c) {
    while (!PIR1bits.TXIF)
        ;
    TXREG = c;
}

void main(void) {
    TRISCbits.TRISC0 = 0;
    SPBRG = 21;
    TXSTA = 0x24; /* TXEN, BRGH */
    RCSTA = 0x90; /* SPEN, CREN */
    while (!RCSTAbits.OERR)
        ;
    LATCbits.LATC0 = 1;
    put(RCREG);
    put(RCREG);
    while (!PORTBbits.RB0)
        ;
    put(PIR1bits.RCIF ? 'Y' : 'N');
    RCSTAbits.CREN = 0;
    RCSTAbits.CREN = 1;
    while (1) {
        while (!PIR1bits.RCIF)
            ;
        put(RCREG);
    }
}
