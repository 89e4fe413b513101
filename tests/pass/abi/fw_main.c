/* The main half of a two-file firmware for the ABI test (see loader.c). */
#include <xc.h>

void main(void) {
    TRISB = 0;      /* CLRF: 1 */
    LATB = 0x5A;    /* MOVLW + MOVWF: 2 */
    TMR1 = 0x1234;  /* high byte then low byte: 2 + 2 */
    LATC = PORTB;   /* MOVF: 1, then MOVWF: 1 */
    Nop();          /* 1 */
}
