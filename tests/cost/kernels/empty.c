/* Nothing between the pin writes: both sides must agree exactly. */
#include "kernel.h"



void main(void)
{
    BEGIN();

    END();
}
