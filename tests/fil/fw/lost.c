/* An ISR longer than its period: Timer0 overflows every 256 Tcy and the ISR
 * takes ISR_DELAY Tcy more, clearing TMR0IF only at its end, so overflows
 * that come while the flag is still set are lost. */
#include <xc.h>

#ifndef ISR_DELAY
#define ISR_DELAY 600
#endif

void __interrupt(high_priority) isr(void) {
    LATCbits.LATC0 ^= 1;
    _delay(ISR_DELAY);
    INTCONbits.TMR0IF = 0;
}

void main(void) {
    TRISCbits.TRISC0 = 0;
    T0CON = 0xC8;
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIE = 1;
    while (1)
        ;
}
