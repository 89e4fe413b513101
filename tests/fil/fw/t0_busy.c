/* The Timer0 toggle with a busy main loop: 32-bit arithmetic on globals that
 * no spin-loop fast-forward can skip. */
#include <xc.h>

volatile unsigned long overflows;
unsigned long work, acc;

void __interrupt(high_priority) isr(void) {
    if (INTCONbits.TMR0IF) {
        INTCONbits.TMR0IF = 0;
        LATCbits.LATC0 ^= 1;
        overflows++;
    }
}

void main(void) {
    TRISCbits.TRISC0 = 0;
    T0CON = 0xC8;
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIE = 1;
    for (;;) {
        work++;
        acc += work ^ (acc >> 3);
    }
}
