/* SFRs reached through computed pointers: a pointer to LATC, a table of
 * register addresses indexed at run time, and a 16-bit register through a
 * pointer (TMR0, high byte written first). */
#include <xc.h>

static volatile unsigned char *const ports[] = {&LATA, &LATB, &LATC};
volatile unsigned char which = 1;

static void set(volatile unsigned char *reg, unsigned char v) { *reg = v; }

void main(void) {
    volatile unsigned short *t0 = &TMR0;
    TRISB = 0;
    TRISC = 0;
    set(&LATC, 0x5A);
    *ports[which] = 0xA5;
    T0CON = 0x08; /* 16-bit, stopped: the written value stays */
    *t0 = 0x1234;
    while (1)
        ;
}
