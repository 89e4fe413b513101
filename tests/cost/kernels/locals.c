/* Arithmetic through 8-bit locals. */
#include "kernel.h"

volatile uint8_t a = 12, b = 34, r;

void main(void)
{
    BEGIN();
    uint8_t t = a;
    uint8_t u = (uint8_t)(t + t + b);
    r = u ^ t;
    END();
}
