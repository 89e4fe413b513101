/* No interrupts: main polls TMR0IF (a spin loop on an SFR) and waits on a
 * volatile flag-like global, toggling RC0 and RC1. */
#include <xc.h>

volatile unsigned char ticks;

void main(void) {
    TRISC = 0xFC;
    LATC = 0;
    T0CON = 0xC1; /* 8-bit, internal, 1:4 */
    for (;;) {
        while (!INTCONbits.TMR0IF)
            ;
        INTCONbits.TMR0IF = 0;
        LATCbits.LATC0 ^= 1;
        if (++ticks == 3) {
            ticks = 0;
            LATCbits.LATC1 ^= 1;
        }
    }
}
