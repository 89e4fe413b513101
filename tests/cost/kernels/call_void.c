/* A call to a function without arguments or result. */
#include "kernel.h"

volatile uint8_t x;

NOINLINE void tick(void)
{
    x++;
}

void main(void)
{
    BEGIN();
    tick();
    END();
}
