/* The slave board's wiring: which PIC18F258 pin does what.  Shared by the
 * slave firmware and the simulator's board definition (boards/). */
#ifndef PHUA_SLAVE_PINS_H
#define PHUA_SLAVE_PINS_H

/* PWM outputs of servos 0..2: RC0..RC2 (LATC bits 0..2). */
#define PIN_PWM_PORT_NAME "RC"
#define PIN_PWM_BIT(i) (i)
#define PIN_PWM_MASK 0x07

/* 74HC4051 select A, B, C: RC3, RC4, RC5 (LATC bits 3..5); INH tied low. */
#define PIN_MUX_SHIFT 3
#define PIN_MUX_MASK 0x38

/* The multiplexer's common output Z goes to AN0 (RA0). */
#define PIN_MUX_ADC_CHANNEL 0

/* Multiplexer inputs: servo lines Y0..Y2, force sensors FL, FR, RL, RR on
 * Y3..Y6, Y7 unused (tied to 0 V). */
#define MUX_SERVO(i) (i)
#define MUX_FORCE(i) (3 + (i))

/* SCU address: RA1..RA3 (3 bits, jumpers to ground or 5 V), read at start-up
 * with PCFG = 1110 (AN0 analog, the rest digital). */
#define PIN_SCU_ID_SHIFT 1
#define PIN_SCU_ID_MASK 0x0E

/* A spare pin, RB0, high while the main loop does its control work (a scope
 * probe on the real board shows the CPU load per period). */
#define PIN_BUSY_BIT 0

#endif
