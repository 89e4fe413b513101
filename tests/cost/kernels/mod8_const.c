/* 8-bit unsigned remainder by 10. */
#include "kernel.h"

volatile uint8_t a = 234, r;

void main(void)
{
    BEGIN();
    r = a % 10;
    END();
}
