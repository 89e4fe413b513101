/* Read of a RAM table at a variable index. */
#include "kernel.h"

uint8_t table[16] = {9, 8, 7, 6, 5, 4, 3, 2, 1};
volatile uint8_t a = 5, r;

void main(void)
{
    BEGIN();
    r = table[a & 15];
    END();
}
