/* Exercises the slave board's wiring: copies the SCU id jumpers (RA1..RA3)
 * to RB4..RB6, then every 20 ms sends pulses of about 1.0, 1.5 and 2.0 ms on
 * RC0, RC1, RC2 and converts each multiplexer channel Y0..Y7 in turn
 * (selects on RC3..RC5, Z on AN0), 100 us after selecting it.  The test
 * reads the results from the traced ADRESH reads. */
#define _XTAL_FREQ 40000000
#include <xc.h>

#include "slave_pins.h"

static void convert(void) {
    ADCON0bits.GO = 1;
    while (ADCON0bits.GO)
        ;
    (void)ADRESH;
}

static void pulses(void) {
    LATC = PIN_PWM_MASK;
    __delay_us(1000);
    LATC = PIN_PWM_MASK & ~0x01;
    __delay_us(500);
    LATC = PIN_PWM_MASK & ~0x03;
    __delay_us(500);
    LATC = 0;
}

static void scan(void) {
    unsigned char ch;
    for (ch = 0; ch < 8; ch++) {
        LATC = (unsigned char)(ch << PIN_MUX_SHIFT);
        __delay_us(100);
        convert();
    }
}

void main(void) {
    TRISA = 0xFF;
    TRISB = 0;
    TRISC = 0;
    LATC = 0;
    ADCON1 = 0x4E; /* left justified, Fosc/64 (TAD 1.6 us), PCFG 1110: AN0 analog */
    ADCON0 = 0x81; /* AN0, on */
    LATB = (unsigned char)(((PORTA & PIN_SCU_ID_MASK) >> PIN_SCU_ID_SHIFT) << 4);
    while (1) {
        pulses();
        scan();
        __delay_us(15000);
    }
}
