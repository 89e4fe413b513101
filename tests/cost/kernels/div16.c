/* 16/16 unsigned divide (K5: 12345/10). */
#include "kernel.h"

volatile uint16_t a = 12345, b = 10, r;

void main(void)
{
    BEGIN();
    r = a / b;
    END();
}
