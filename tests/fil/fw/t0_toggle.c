/* Timer0 overflow interrupt toggling RC0 and counting; main loop idle.
 * T0CON_VALUE selects the prescaler (default: 8-bit, internal, 1:1).
 * QUIET_PR2: Timer2 also runs, 1:1 with that period, its interrupt off. */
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
#ifdef QUIET_PR2
    PR2 = QUIET_PR2;
    T2CON = 0x04; /* TMR2ON, prescale and postscale 1:1 */
#endif
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIE = 1;
    while (1)
        ;
}
