/* 16-bit times a constant (K4's period * 10). */
#include "kernel.h"

volatile uint16_t a = 1234, r;

void main(void)
{
    BEGIN();
    r = a * 10;
    END();
}
