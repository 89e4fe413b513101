/* uint8_t times 10 into 16 bits. */
#include "kernel.h"

volatile uint8_t a = 123;
volatile uint16_t r;

void main(void)
{
    BEGIN();
    r = a * 10;
    END();
}
