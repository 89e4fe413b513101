/* Timer1 overflow on the low-priority vector (IPEN, TMR1IP=0) toggling RC2;
 * T1CON_VALUE chooses the prescaler (default 1:1, internal clock). */
#include <xc.h>

#ifndef T1CON_VALUE
#define T1CON_VALUE 0x81 /* RD16, 1:1, internal, on */
#endif

void __interrupt(low_priority) isr_low(void) {
    if (PIR1bits.TMR1IF) {
        PIR1bits.TMR1IF = 0;
        LATCbits.LATC2 ^= 1;
    }
}

void __interrupt(high_priority) isr_high(void) {
}

void main(void) {
    TRISCbits.TRISC2 = 0;
    LATCbits.LATC2 = 0;
    RCONbits.IPEN = 1;
    IPR1bits.TMR1IP = 0;
    PIE1bits.TMR1IE = 1;
    T1CON = T1CON_VALUE;
    INTCONbits.GIEL = 1;
    INTCONbits.GIEH = 1;
    while (1)
        ;
}
