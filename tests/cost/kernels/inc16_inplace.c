/* 16-bit add of a constant in place (K2's bres += 256). */
#include "kernel.h"

volatile uint16_t bres = 1000;

void main(void)
{
    BEGIN();
    bres += 256;
    END();
}
