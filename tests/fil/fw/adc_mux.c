/* An external 4051 multiplexer on RB0..RB2 (A, B, C) in front of AN0: settle
 * on Y0, switch to Y1 and convert a few cycles later (too early: the hold
 * capacitor is still charging), then wait and convert again (settled).  The
 * test reads the results from the traced ADRES reads. */
#include <xc.h>

static unsigned short convert(void) {
    ADCON0bits.GO = 1;
    while (ADCON0bits.GO)
        ;
    return ADRES;
}

volatile unsigned short early, settled;

void main(void) {
    unsigned char i;
    TRISB = 0xF8;
    LATB = 0; /* Y0 */
    ADCON1 = 0xCE;
    ADCON0 = 0x81;
    for (i = 0; i < 100; i++)
        Nop();
    LATB = 1; /* Y1 */
    Nop();
    Nop();
    Nop();
    Nop();
    Nop();
    early = convert();
    for (i = 0; i < 100; i++)
        Nop();
    settled = convert();
    while (1)
        ;
}
