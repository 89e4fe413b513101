/* 16-bit shift by a variable amount. */
#include "kernel.h"

volatile uint16_t a = 3, r;
volatile uint8_t n = 5;

void main(void)
{
    BEGIN();
    r = a << n;
    END();
}
