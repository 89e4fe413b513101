/* Filling 8 bytes through an incremented pointer. */
#include "kernel.h"

uint8_t buf[8];
volatile uint8_t r;

void main(void)
{
    BEGIN();
    uint8_t *p = buf;
    for (uint8_t i = 0; i < 8; i++)
        *p++ = i;
    r = buf[7];
    END();
}
