/* ISR entry and exit: main sets TMR0IF with TMR0IE and GIE set, the high
 * priority ISR clears it and counts.  The interval holds the interrupt's
 * latency, the compiler's context save and restore, the body and RETFIE. */
#include "kernel.h"

volatile uint8_t count;

void __interrupt(high_priority) isr(void)
{
    INTCONbits.TMR0IF = 0;
    count++;
}

void main(void)
{
    T0CON = 0; /* Timer0 stopped: the only interrupt is the one main raises */
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIE = 1;
    BEGIN();
    INTCONbits.TMR0IF = 1;
    Nop();
    END();
}
