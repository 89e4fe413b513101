/* 32/32 unsigned divide. */
#include "kernel.h"

volatile uint32_t a = 1234567, b = 1000, r;

void main(void)
{
    BEGIN();
    r = a / b;
    END();
}
