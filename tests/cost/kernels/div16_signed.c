/* 16/16 signed divide. */
#include "kernel.h"

volatile int16_t a = -12345, b = 10, r;

void main(void)
{
    BEGIN();
    r = a / b;
    END();
}
