/* Timer0 interrupt whose first action is to raise RC0; main busy in a loop of
 * Nops so the interrupt lands inside code, not inside a skipped spin. */
#include <xc.h>

void __interrupt(high_priority) isr(void) {
    LATCbits.LATC0 = 1;
    INTCONbits.TMR0IF = 0;
    LATCbits.LATC0 = 0;
}

void main(void) {
    TRISCbits.TRISC0 = 0;
    T0CON = 0xC8;
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIE = 1;
    for (;;) {
        Nop();
        Nop();
        Nop();
    }
}
