#include <xc.h>

volatile unsigned char n;

void __interrupt(high_priority)
isr(void)
{
    n++;
}

void main(void) {}
