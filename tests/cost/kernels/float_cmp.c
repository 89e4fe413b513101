/* float compare. */
#include "kernel.h"

volatile float a = 3.14159f, b = 2.71828f;
volatile uint8_t r;

void main(void)
{
    BEGIN();
    if (a < b)
        r = 1;
    else
        r = 2;
    END();
}
