/* K2 (reference section 4): the lc-meter Timer2 tick's 16-bit accumulator,
 * `bres += 256; if (bres >= 5000)`, up to the branch.  XC8 1.34 PRO: 6
 * instructions (+MOVLB), 7-8 Tcy; Lite: 9 + BTFSS/BRA, 11-12 Tcy.  The taken
 * branch's body here is MOVLW, MOVWF (2; Lite + MOVLB, 3).
 * published: xc8-pro 9.5 xc8-free 14.5 */
#include "kernel.h"

volatile uint16_t bres = 4900;
volatile uint8_t r;

void main(void)
{
    BEGIN();
    bres += 256;
    if (bres >= 5000)
        r = 1;
    END();
}
