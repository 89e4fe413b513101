/* 32-bit add. */
#include "kernel.h"

volatile uint32_t a = 100000, b = 2345678, r;

void main(void)
{
    BEGIN();
    r = a + b;
    END();
}
