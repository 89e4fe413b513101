/* float add. */
#include "kernel.h"

volatile float a = 3.14159f, b = 2.71828f, r;

void main(void)
{
    BEGIN();
    r = a + b;
    END();
}
