/* Read of a const (program memory) table at a variable index. */
#include "kernel.h"

const uint8_t table[8] = {10, 20, 30, 40, 50, 60, 70, 80};
volatile uint8_t a = 5, r;

void main(void)
{
    BEGIN();
    r = table[a & 7];
    END();
}
