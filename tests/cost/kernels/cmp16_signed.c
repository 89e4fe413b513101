/* 16-bit signed compare and branch. */
#include "kernel.h"

volatile int16_t a = -10, b = 20;
volatile uint8_t r;

void main(void)
{
    BEGIN();
    if (a < b)
        r = 1;
    else
        r = 2;
    END();
}
