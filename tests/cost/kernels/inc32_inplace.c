/* 32-bit increment in place (msecs++). */
#include "kernel.h"

volatile uint32_t msecs = 65535;

void main(void)
{
    BEGIN();
    msecs++;
    END();
}
