/* K2 whole: bres += 256; if (bres >= 5000) bres -= 5000. */
#include "kernel.h"

volatile uint16_t bres = 4900;

void main(void)
{
    BEGIN();
    bres += 256;
    if (bres >= 5000)
        bres -= 5000;
    END();
}
