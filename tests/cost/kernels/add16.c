/* 16-bit add. */
#include "kernel.h"

volatile uint16_t a = 1000, b = 2345, r;

void main(void)
{
    BEGIN();
    r = a + b;
    END();
}
