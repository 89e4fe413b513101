/* Timer1 RD16 buffering: write TMR1H then TMR1L, let the low byte roll over,
 * read TMR1L then TMR1H (through the 16-bit name TMR1), publish the reads on
 * ports B and C. */
#include <xc.h>

void main(void) {
    unsigned short t;
    unsigned char i;
    T1CON = 0x81; /* RD16, internal clock, 1:1, on */
    TMR1H = 0x12;
    TMR1L = 0xF0;
    for (i = 0; i < 20; i++)
        Nop();
    t = TMR1;
    TRISB = 0;
    TRISC = 0;
    LATB = (unsigned char)t;
    LATC = (unsigned char)(t >> 8);
    while (1)
        ;
}
