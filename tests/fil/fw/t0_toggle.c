/* Timer0 overflow interrupt toggling RC0 and counting; main loop idle.
 * T0CON_VALUE selects the prescaler (default: 8-bit, internal, 1:1). */
#include <xc.h>

#ifndef T0CON_VALUE
#define T0CON_VALUE 0xC8 /* TMR0ON | T08BIT | PSA */
#endif

volatile unsigned long overflows;

void __interrupt(high_priority) isr(void) {
    if (INTCONbits.TMR0IF) {
        INTCONbits.TMR0IF = 0;
        LATCbits.LATC0 ^= 1;
        overflows++;
    }
}

void main(void) {
    TRISCbits.TRISC0 = 0;
    LATCbits.LATC0 = 0;
    T0CON = T0CON_VALUE;
    TMR0L = 0;
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIE = 1;
    while (1)
        ;
}
