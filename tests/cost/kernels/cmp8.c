/* 8-bit unsigned compare and branch. */
#include "kernel.h"

volatile uint8_t a = 10, b = 20, r;

void main(void)
{
    BEGIN();
    if (a < b)
        r = 1;
    else
        r = 2;
    END();
}
