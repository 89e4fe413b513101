/* Switch over 8 dense cases on uint8_t, case 5 taken; the values follow no
 * rule that clang could compute instead of switching. */
#include "kernel.h"

volatile uint8_t a = 5, r;

void main(void)
{
    BEGIN();
    switch (a) {
    case 0:
        r = 7;
        break;
    case 1:
        r = 2;
        break;
    case 2:
        r = 9;
        break;
    case 3:
        r = 4;
        break;
    case 4:
        r = 11;
        break;
    case 5:
        r = 3;
        break;
    case 6:
        r = 8;
        break;
    case 7:
        r = 5;
        break;
    default:
        r = 0;
    }
    END();
}
