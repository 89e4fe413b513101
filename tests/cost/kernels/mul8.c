/* 8x8 -> 16 unsigned multiply (MULWF). */
#include "kernel.h"

volatile uint8_t a = 200, b = 150;
volatile uint16_t r;

void main(void)
{
    BEGIN();
    r = (uint16_t)a * b;
    END();
}
