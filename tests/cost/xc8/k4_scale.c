/* K4 (reference section 4): lc-meter's `ms += period_10ms * 10;`, a 16-bit
 * value times a constant accumulated into 32 bits.  XC8 1.34 PRO with speed
 * options: 9 Tcy for the multiply (MOVLW, MULWF, 2 MOVFF, MULWF, MOVF, ADDWF)
 * and 7 for the 32-bit add.
 * published: xc8-pro 16 */
#include "kernel.h"

volatile uint32_t ms = 100000;
volatile uint16_t period_10ms = 1234;

void main(void)
{
    BEGIN();
    ms += period_10ms * 10u;
    END();
}
