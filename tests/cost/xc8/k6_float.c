/* K6 (reference section 4): lc-meter's `Cin = F2*F2*(F1*F1 - F3*F3)*CCal;`
 * in 32-bit floats.  XC8 1.34 PRO with speed options: 5 ___flmul and 1
 * ___flsub, each with 8 MOVFF in and 4 out: about 5 x (420 + 24) + (244 + 24)
 * = 2490 Tcy.
 * published: xc8-pro 2490 */
#include "kernel.h"

volatile float F1 = 1.25e6f, F2 = 1.0e6f, F3 = 0.9e6f, CCal = 1.0e-9f, Cin;

void main(void)
{
    BEGIN();
    Cin = F2 * F2 * (F1 * F1 - F3 * F3) * CCal;
    END();
}
