/* Struct field updates of a global struct. */
#include "kernel.h"

struct point {
    uint8_t x;
    uint16_t y;
    uint8_t z;
};
volatile struct point s = {5, 300, 0};

void main(void)
{
    BEGIN();
    s.y += s.x;
    s.z = s.y > 200;
    END();
}
