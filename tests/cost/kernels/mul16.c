/* 16x16 -> 16 unsigned multiply. */
#include "kernel.h"

volatile uint16_t a = 1234, b = 56, r;

void main(void)
{
    BEGIN();
    r = a * b;
    END();
}
