/* int16_t to float. */
#include "kernel.h"

volatile int16_t a = -1234;
volatile float r;

void main(void)
{
    BEGIN();
    r = a;
    END();
}
