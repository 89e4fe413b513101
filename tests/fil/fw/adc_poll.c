/* A/D conversions polled on GO/DONE: ADCON1_VALUE and ADCON0_VALUE choose the
 * TAD and the channel; each result is published on LATB (low) and LATC
 * (high) and the next conversion starts after an acquisition delay. */
#include <xc.h>

#ifndef ADCON1_VALUE
#define ADCON1_VALUE 0xCE /* right-justified, ADCS2, AN0 only */
#endif
#ifndef ADCON0_VALUE
#define ADCON0_VALUE 0x81 /* TAD 64 Tosc (with ADCS2), AN0, ADON */
#endif

void main(void) {
    unsigned char i;
    unsigned short r;
    TRISB = 0;
    TRISC = 0;
    ADCON1 = ADCON1_VALUE;
    ADCON0 = ADCON0_VALUE;
    while (1) {
        for (i = 0; i < 50; i++)
            Nop();
        PIR1bits.ADIF = 0;
        ADCON0bits.GO = 1;
        while (ADCON0bits.GO)
            ;
        r = ADRES;
        LATB = (unsigned char)r;
        LATC = (unsigned char)(r >> 8);
    }
}
