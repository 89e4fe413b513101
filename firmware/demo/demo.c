/* Demo firmware for the pic18sim main job until the robot's own firmware
 * exists: a 1 ms Timer0 tick (high priority) and a servo-style pulse on RC1
 * every 20 ms timed by a busy-wait, which the tick preempts, so the pulse
 * stretches by the ISR's cycles, as it would on the part.
 *   RC0: toggles every tick (500 Hz square wave)
 *   RC1: 1.5 ms pulse every 20 ms
 *   RC2: high while main waits for the tick (a spin loop) */
#include <xc.h>

#define _XTAL_FREQ 40000000UL
#define TICK_COUNTS 1250u /* 1 ms at Fosc/4 = 10 MHz with a 1:8 prescaler */

volatile unsigned char ticks;

void __interrupt(high_priority) tick_isr(void) {
    if (INTCONbits.TMR0IF) {
        TMR0 = (unsigned short)(65536u - TICK_COUNTS);
        INTCONbits.TMR0IF = 0;
        LATCbits.LATC0 ^= 1;
        ticks++;
    }
}

static void wait_ticks(unsigned char n) {
    unsigned char start = ticks;
    LATCbits.LATC2 = 1;
    while ((unsigned char)(ticks - start) < n)
        ;
    LATCbits.LATC2 = 0;
}

void main(void) {
    TRISC = 0xF8;
    LATC = 0;
    T0CON = 0x82; /* on, 16-bit, internal clock, 1:8 */
    TMR0 = (unsigned short)(65536u - TICK_COUNTS);
    INTCONbits.TMR0IE = 1;
    INTCONbits.GIE = 1;
    for (;;) {
        LATCbits.LATC1 = 1;
        __delay_us(1500);
        LATCbits.LATC1 = 0;
        wait_ticks(20);
    }
}
