/* K1a (reference section 4): the ISR `if (INT0IF) { INT0IF = 0; INT0IE = 0;
 * counter++; }` (LucasCyka/pic18fXC8, XC8 2.45 Free): body 13 Tcy, flag set
 * to resume 15 in gpsim, whose vectoring takes 2 Tcy where the part takes 3
 * (pic18sim's latency): 16, plus the BSF that sets the flag.
 * published: xc8-free 17 */
#include "kernel.h"

volatile int16_t counter;

void __interrupt(high_priority) isr(void)
{
    if (INTCONbits.INT0IF) {
        INTCONbits.INT0IF = 0;
        INTCONbits.INT0IE = 0;
        counter++;
    }
}

void main(void)
{
    INTCONbits.INT0IE = 1;
    INTCONbits.GIE = 1;
    BEGIN();
    INTCONbits.INT0IF = 1;
    END();
}
