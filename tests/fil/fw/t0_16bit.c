/* 16-bit Timer0 buffering: write TMR0H then TMR0L, let the low byte roll
 * over, read TMR0L then TMR0H (through the 16-bit name TMR0), publish the
 * reads on ports B and C. */
#include <xc.h>

void main(void) {
    unsigned short t;
    unsigned char i;
    T0CON = 0x88; /* on, 16-bit, internal, no prescaler */
    TMR0H = 0x12;
    TMR0L = 0xF0;
    for (i = 0; i < 20; i++)
        Nop();
    t = TMR0;
    TRISB = 0;
    TRISC = 0;
    LATB = (unsigned char)t;
    LATC = (unsigned char)(t >> 8);
    while (1)
        ;
}
