/* 16%16 unsigned remainder. */
#include "kernel.h"

volatile uint16_t a = 12345, b = 10, r;

void main(void)
{
    BEGIN();
    r = a % b;
    END();
}
