/* Three software PWM channels on RC0..RC2 in the slave's style, as a test
 * firmware for the rig and the scope: Timer1 (1:4) starts a period every
 * 50 000 counts (20 ms at 40 MHz, plus the reload's latency) by raising
 * all three pins and starting Timer2 for the 1 ms every pulse has; Timer2
 * then ticks the fall zone in steps of 55 Tcy and each pin falls at its
 * step (WIDTH0..2 in steps: 0 = 1.0 ms, 90 = 1.5 ms, 180 = 2.0 ms).  RB0 is
 * high inside the ISR. */
#include <xc.h>

#include "slave_pins.h"

#ifndef WIDTH0
#define WIDTH0 0
#endif
#ifndef WIDTH1
#define WIDTH1 90
#endif
#ifndef WIDTH2
#define WIDTH2 180
#endif
#define STEPS 180
#define RELOAD (65536u - 50000u)

static unsigned char step, in_zone;

static void start_period(void) {
    TMR1H = RELOAD >> 8;
    TMR1L = RELOAD & 0xFF;
    PIR1bits.TMR1IF = 0;
    LATC |= PIN_PWM_MASK;
    T2CON = 0;
    TMR2 = 0;
    PR2 = 249;
    T2CON = 0x4D; /* 1:4 prescale, 1:10 postscale, on: 10 000 Tcy */
    in_zone = 0;
}

static void fall_zone_step(void) {
    unsigned char fall = 0;
    PIR1bits.TMR2IF = 0;
    if (!in_zone) {
        T2CON = 0;
        TMR2 = 0;
        PR2 = 54;
        T2CON = 0x04; /* 1:1, 1:1, on: 55 Tcy */
        in_zone = 1;
        step = 0;
    }
    if (step >= WIDTH0)
        fall |= 0x01;
    if (step >= WIDTH1)
        fall |= 0x02;
    if (step >= WIDTH2)
        fall |= 0x04;
    LATC &= (unsigned char)~fall;
    if (++step > STEPS)
        T2CON = 0;
}

void __interrupt(high_priority) isr(void) {
    LATBbits.LATB0 = 1;
    if (PIR1bits.TMR1IF)
        start_period();
    if (PIR1bits.TMR2IF)
        fall_zone_step();
    LATBbits.LATB0 = 0;
}

void main(void) {
    TRISB = 0;
    TRISC = 0;
    LATC = 0;
    LATB = 0;
    TMR1H = 0xFF;
    TMR1L = 0xF0;
    T1CON = 0xA1; /* RD16, 1:4, internal, on */
    PIE1bits.TMR1IE = 1;
    PIE1bits.TMR2IE = 1;
    INTCONbits.PEIE = 1;
    INTCONbits.GIE = 1;
    while (1)
        ;
}
