/* PIC2: low-level servo control - software PWM on Timer1/Timer2, sensing on
 * Timer0 and the ADC through the multiplexer, and the interrupt routines
 * (highISR: actuation and sensing; lowISR: CAN). */
#ifndef PHUA_PIC2_H
#define PHUA_PIC2_H

#include "GLOBAL.h"

/* The crystal with the PLL: Fosc 40 MHz, Tcy 100 ns (XC8's name, which
 * __delay_us also uses).  The timer constants of PIC2.c and the CAN bit
 * timing derive from it; a build define gives the 20 MHz variant (F23). */
#ifndef _XTAL_FREQ
#define _XTAL_FREQ 40000000UL
#endif
#define TCY_PER_US (_XTAL_FREQ / 4000000UL)

/* Position law of the servo output line: degrees = ((adc * SERVO_ADC_SLOPE)
 * >> 8) + servoOffset[i], adc the period's minimum (10 bits).  calibration()
 * sets the offsets. */
#define SERVO_ADC_SLOPE 225
extern volatile short servoOffset[N_SERVOS];
/* The last finished period's minimum of each servo line (raw, 10 bits). */
extern volatile word servoMinAdc[N_SERVOS];
/* Force sensors: the last 7-bit readings (0..127) and the calibration
 * offsets added to them: result = reading + offset (sampleExtraSensors).
 * calibration() sets offset = 128 - mean reading, 1..128: unsigned, so the
 * 8-bit result reading + offset stays within 1..255 (docs/control.md). */
extern volatile byte forceRaw7[N_SPECIAL_SENSORS];
extern volatile byte forceOffset[N_SPECIAL_SENSORS];
/* Ticks (PWM periods) since start-up, counted at each Timer1 rise. */
extern volatile word tickCount;

void initPic(void);
void wait(word ms);
void waitTick(void);
void servoActuation(byte i, signed char position);
void statusPWM(bool on);
void statusFilter(bool on);
signed char limitPosition(short position);
/* The manual's delay: about `us` microseconds of nop instructions. */
void delay(word us);

#endif
