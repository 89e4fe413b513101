/* 16-bit arithmetic shift right by 2. */
#include "kernel.h"

volatile int16_t a = -1000, r;

void main(void)
{
    BEGIN();
    r = a >> 2;
    END();
}
