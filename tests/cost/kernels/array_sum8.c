/* Sum of 16 uint8_t array elements into uint16_t, 8-bit counter (K3'). */
#include "kernel.h"

uint8_t arr[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
volatile uint16_t r;

void main(void)
{
    BEGIN();
    uint16_t sum = 0;
    for (uint8_t i = 0; i < 16; i++)
        sum += arr[i];
    r = sum;
    END();
}
