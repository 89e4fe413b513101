/* 32-bit unsigned compare with a constant (K2-like: x >= 5000). */
#include "kernel.h"

volatile uint32_t a = 70000;
volatile uint8_t r;

void main(void)
{
    BEGIN();
    if (a >= 5000)
        r = 1;
    else
        r = 2;
    END();
}
