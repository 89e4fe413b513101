/* 16-bit and/or/xor of globals and constants. */
#include "kernel.h"

volatile uint16_t a = 0x1234, b = 0x0FF0, r;

void main(void)
{
    BEGIN();
    r = (a & b) | (a ^ 0x00FF);
    END();
}
