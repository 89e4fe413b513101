#include <xc.h>

volatile unsigned char n;

void __interrupt(high_priority) high(void) { INTCONbits.TMR0IF = 0; n++; }
void __interrupt(low_priority) low(void) { PIR1bits.TMR1IF = 0; n--; }

void main(void)
{
    LATBbits.LATB0 = 1;
    for (;;)
        ;
}
