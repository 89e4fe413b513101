/* PIC2: low-level servo control - software PWM on Timer1/Timer2, sensing on
 * Timer0 and the ADC through the multiplexer, and the interrupt routines
 * (highISR: actuation and sensing; lowISR: CAN). */
#ifndef PHUA_PIC2_H
#define PHUA_PIC2_H

#include "GLOBAL.h"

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

#endif
