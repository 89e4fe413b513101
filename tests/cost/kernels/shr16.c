/* 16-bit logical shift right by a constant. */
#include "kernel.h"

volatile uint16_t a = 0xABCD, r;

void main(void)
{
    BEGIN();
    r = a >> 4;
    END();
}
