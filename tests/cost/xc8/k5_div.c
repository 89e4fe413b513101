/* K5 (reference section 4): lc-meter's `n /= base;`, a 16-bit value divided
 * by an 8-bit one, 12345 / 10.  XC8 1.34 PRO: 4 Tcy of marshalling, the call
 * to ___lwdiv (356 Tcy measured in gpsim) and 2 MOVFF back: about 367.
 * published: xc8-pro 367 */
#include "kernel.h"

volatile uint16_t n = 12345;
volatile uint8_t base = 10;

void main(void)
{
    BEGIN();
    n /= base;
    END();
}
