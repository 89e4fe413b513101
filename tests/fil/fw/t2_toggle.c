/* Timer2 interrupt toggling RC0; PR2_VALUE and T2CON_VALUE choose the period
 * (PR2+1) x prescale x postscale. */
#include <xc.h>

#ifndef PR2_VALUE
#define PR2_VALUE 199
#endif
#ifndef T2CON_VALUE
#define T2CON_VALUE 0x04 /* TMR2ON, 1:1, 1:1 */
#endif

void __interrupt(high_priority) isr(void) {
    if (PIR1bits.TMR2IF) {
        PIR1bits.TMR2IF = 0;
        LATCbits.LATC0 ^= 1;
    }
}

void main(void) {
    TRISCbits.TRISC0 = 0;
    LATCbits.LATC0 = 0;
    PR2 = PR2_VALUE;
    T2CON = T2CON_VALUE;
    PIE1bits.TMR2IE = 1;
    INTCONbits.PEIE = 1;
    INTCONbits.GIE = 1;
    while (1)
        ;
}
