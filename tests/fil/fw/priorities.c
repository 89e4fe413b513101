/* IPEN=1: Timer0 (high priority, every 256 Tcy) and a software-requested
 * low-priority interrupt (TMR1IF set by firmware, TMR1IP = 0).
 * RC0: toggled by the high ISR.  RC1: high while the low ISR runs.
 * RC2: high while the high ISR runs.  The high ISR requests the low one every
 * 4th overflow and then busy-waits, so a low request arrives inside it. */
#include <xc.h>

volatile unsigned char n;

void __interrupt(high_priority) high_isr(void) {
    LATCbits.LATC2 = 1;
    INTCONbits.TMR0IF = 0;
    LATCbits.LATC0 ^= 1;
    if ((++n & 3) == 0) {
        PIR1bits.TMR1IF = 1;
        _delay(40);
    }
    LATCbits.LATC2 = 0;
}

void __interrupt(low_priority) low_isr(void) {
    LATCbits.LATC1 = 1;
    PIR1bits.TMR1IF = 0;
    _delay(600); /* longer than the Timer0 period: the high ISR must preempt */
    LATCbits.LATC1 = 0;
}

void main(void) {
    TRISC = 0xF8;
    LATC = 0;
    RCONbits.IPEN = 1;
    IPR1bits.TMR1IP = 0;
    PIE1bits.TMR1IE = 1;
    INTCON2bits.TMR0IP = 1;
    T0CON = 0xC8;
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIEL = 1;
    INTCONbits.GIEH = 1;
    while (1)
        ;
}
