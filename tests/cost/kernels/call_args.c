/* A call with a 16-bit and an 8-bit argument returning 16 bits. */
#include "kernel.h"

volatile uint16_t a = 1000, r;
volatile uint8_t b = 7;

NOINLINE uint16_t scale(uint16_t v, uint8_t k)
{
    return v + k;
}

void main(void)
{
    BEGIN();
    r = scale(a, b);
    END();
}
