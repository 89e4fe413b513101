/* K7 (reference section 4): `switch (counter) { case 0..3 }` on an int
 * (16 bits under XC8), case 0 taken (LucasCyka/pic18fXC8, XC8 2.45 Free):
 * 2 MOVFF, the high-byte test and the 13-instruction "simple_byte" chain,
 * about 14 Tcy to the case.  Each case here stores a constant (2 Tcy) and
 * branches out (2), so the figure is 14 + 4.
 * published: xc8-free 18 */
#include "kernel.h"

volatile int16_t counter = 0;
volatile uint8_t r;

void main(void)
{
    BEGIN();
    switch (counter) {
    case 0:
        r = 10;
        break;
    case 1:
        r = 20;
        break;
    case 2:
        r = 30;
        break;
    case 3:
        r = 40;
        break;
    }
    END();
}
