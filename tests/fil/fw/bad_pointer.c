/* Firmware bugs the simulator must report clearly, not crash on:
 * ABSOLUTE: a register reached through a PIC18 data address as a pointer;
 * OUTSIDE: a pointer walked from an SFR down into general-purpose RAM. */
#include <xc.h>

volatile unsigned char *volatile target;

void main(void) {
#if defined(ABSOLUTE)
    target = (volatile unsigned char *)0xF80;
#else
    target = &TRISA;
    target -= 0x200;
#endif
    *target = 1;
    while (1)
        ;
}
