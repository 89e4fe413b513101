/* Single-bit test of a global (BTFSS). */
#include "kernel.h"

volatile uint8_t a = 0x10, r;

void main(void)
{
    BEGIN();
    if (a & 0x10)
        r = 1;
    END();
}
