/* Counts Timer0 overflows in a global and shows the count on port B: two
 * instances must count independently. */
#include <xc.h>

unsigned char count;

void __interrupt(high_priority) isr(void) {
    INTCONbits.TMR0IF = 0;
    count++;
    LATB = count;
}

void main(void) {
    TRISB = 0;
    T0CON = 0xC8;
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIE = 1;
    while (1)
        ;
}
