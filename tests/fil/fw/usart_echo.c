/* USART echo at 115200 Bd nominal (40 MHz, BRGH=1, SPBRG=21: 113636 Bd):
 * every byte received is sent back; RC0 toggles at each echo. */
#include <xc.h>

void main(void) {
    TRISCbits.TRISC0 = 0;
    SPBRG = 21;
    TXSTA = 0x24; /* TXEN, BRGH */
    RCSTA = 0x90; /* SPEN, CREN */
    while (1) {
        while (!PIR1bits.RCIF)
            ;
        unsigned char c = RCREG;
        while (!PIR1bits.TXIF)
            ;
        TXREG = c;
        LATCbits.LATC0 ^= 1;
    }
}
