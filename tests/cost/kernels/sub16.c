/* 16-bit subtract. */
#include "kernel.h"

volatile uint16_t a = 5000, b = 1234, r;

void main(void)
{
    BEGIN();
    r = a - b;
    END();
}
