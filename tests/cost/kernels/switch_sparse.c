/* Switch over 5 sparse cases on uint8_t, case 100 taken. */
#include "kernel.h"

volatile uint8_t a = 100, r;

void main(void)
{
    BEGIN();
    switch (a) {
    case 3:
        r = 1;
        break;
    case 17:
        r = 2;
        break;
    case 100:
        r = 3;
        break;
    case 200:
        r = 4;
        break;
    case 250:
        r = 5;
        break;
    default:
        r = 0;
    }
    END();
}
