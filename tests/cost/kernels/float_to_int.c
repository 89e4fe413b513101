/* float to int16_t. */
#include "kernel.h"

volatile float a = -1234.5f;
volatile int16_t r;

void main(void)
{
    BEGIN();
    r = (int16_t)a;
    END();
}
