/* A while loop counting an 8-bit variable down to 0. */
#include "kernel.h"

volatile uint8_t a = 10, r;

void main(void)
{
    BEGIN();
    uint8_t n = a;
    while (n--)
        r += 2;
    END();
}
