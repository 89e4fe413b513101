/* A firmware that runs correctly for a while, then commits one of the
 * faults a host build can hit (FAULT_NULL, FAULT_DIV0, FAULT_RECURSION,
 * FAULT_OVERRUN): the runner must report it with the MCU and the cycle and
 * still write its outputs.  RC0 toggles on every Timer0 overflow (8-bit,
 * 1:1: every 256 Tcy); the fault comes in main after FAULT_AFTER toggles. */
#include <xc.h>

#ifndef FAULT_AFTER
#define FAULT_AFTER 20
#endif

volatile unsigned char toggles;
unsigned char *nowhere; /* not volatile: a plain host store, no runtime check */
volatile unsigned char divisor;
unsigned char table[16];

void __interrupt(high_priority) isr(void) {
    if (INTCONbits.TMR0IF) {
        INTCONbits.TMR0IF = 0;
        LATCbits.LATC0 ^= 1;
        toggles++;
    }
}

unsigned recurse(unsigned depth) {
    volatile unsigned char frame[64];
    frame[depth & 63] = (unsigned char)depth;
    return recurse(depth + 1) + frame[0];
}

void fault(void) {
#if defined(FAULT_NULL)
    *nowhere = 1;
#elif defined(FAULT_DIV0)
    LATB = (unsigned char)(100 / divisor);
#elif defined(FAULT_RECURSION)
    LATB = (unsigned char)recurse(0);
#elif defined(FAULT_OVERRUN)
    for (unsigned long i = 0;; ++i)
        ((volatile unsigned char *)table)[i] = 0xA5;
#endif
}

void main(void) {
    TRISCbits.TRISC0 = 0;
    TRISB = 0;
    T0CON = 0xC8; /* TMR0ON | T08BIT | PSA */
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIE = 1;
    while (toggles < FAULT_AFTER)
        ;
    fault();
    while (1)
        ;
}
