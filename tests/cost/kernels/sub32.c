/* 32-bit subtract. */
#include "kernel.h"

volatile int32_t a = -100000, b = 2345678, r;

void main(void)
{
    BEGIN();
    r = a - b;
    END();
}
