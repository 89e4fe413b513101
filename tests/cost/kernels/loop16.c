/* A loop of 20 iterations on a 16-bit counter, incrementing a volatile. */
#include "kernel.h"

volatile uint8_t x;

void main(void)
{
    BEGIN();
    for (uint16_t i = 0; i < 20; i++)
        x++;
    END();
}
