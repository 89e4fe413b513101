/* Setting, toggling and testing bitfields of a global. */
#include "kernel.h"

struct flags {
    unsigned a : 1;
    unsigned b : 1;
    unsigned c : 1;
};
volatile struct flags f;
volatile uint8_t r;

void main(void)
{
    BEGIN();
    f.a = 1;
    f.b = !f.b;
    if (f.a)
        r = 1;
    END();
}
