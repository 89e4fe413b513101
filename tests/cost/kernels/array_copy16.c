/* Copy of 8 uint16_t elements, 8-bit counter. */
#include "kernel.h"

uint16_t src[8] = {1, 2, 3, 4, 5, 6, 7, 8}, dst[8];
volatile uint8_t r;

void main(void)
{
    BEGIN();
    for (uint8_t i = 0; i < 8; i++)
        dst[i] = src[i];
    r = (uint8_t)dst[7];
    END();
}
