/* Switch over 8 dense cases on uint8_t, case 5 taken. */
#include "kernel.h"

volatile uint8_t a = 5, r;

void main(void)
{
    BEGIN();
    switch (a) {
    case 0:
        r = 1;
        break;
    case 1:
        r = 4;
        break;
    case 2:
        r = 7;
        break;
    case 3:
        r = 10;
        break;
    case 4:
        r = 13;
        break;
    case 5:
        r = 16;
        break;
    case 6:
        r = 19;
        break;
    case 7:
        r = 22;
        break;
    default:
        r = 0;
    }
    END();
}
