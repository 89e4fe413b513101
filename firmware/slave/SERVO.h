/* SERVO: calibration at start-up, the servos' references and the four
 * controllers (open loop, incremental PID, reaction forces, Jacobian). */
#ifndef PHUA_SERVO_H
#define PHUA_SERVO_H

#include "GLOBAL.h"

void calibration(void);
void servoRequest(byte i, signed char position);
void initController(void);
void controller(void);

#endif
