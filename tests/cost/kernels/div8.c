/* 8/8 unsigned divide. */
#include "kernel.h"

volatile uint8_t a = 200, b = 7, r;

void main(void)
{
    BEGIN();
    r = a / b;
    END();
}
