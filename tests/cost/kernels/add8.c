/* 8-bit add of two volatile globals. */
#include "kernel.h"

volatile uint8_t a = 100, b = 27, r;

void main(void)
{
    BEGIN();
    r = a + b;
    END();
}
