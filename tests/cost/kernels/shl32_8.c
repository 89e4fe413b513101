/* 32-bit shift left by 8 (a byte move). */
#include "kernel.h"

volatile uint32_t a = 0x123456, r;

void main(void)
{
    BEGIN();
    r = a << 8;
    END();
}
