/* 8-bit shift left by a constant. */
#include "kernel.h"

volatile uint8_t a = 5, r;

void main(void)
{
    BEGIN();
    r = a << 3;
    END();
}
