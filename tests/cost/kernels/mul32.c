/* 32x32 -> 32 multiply. */
#include "kernel.h"

volatile uint32_t a = 123456, b = 789, r;

void main(void)
{
    BEGIN();
    r = a * b;
    END();
}
