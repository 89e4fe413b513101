/* SERVO: calibration at start-up, the servos' references and the four
 * controllers (open loop, incremental PID, reaction forces, Jacobian).
 * Order: calibration(), initTrajectory(), initController(), then per tick
 * trajectory() and controller().  Laws and scales: docs/control.md. */
#ifndef PHUA_SERVO_H
#define PHUA_SERVO_H

#include "GLOBAL.h"

/* The balance controllers' velocity limit, 1/16 degree per tick
 * (16: 1 degree per 20 ms, 50 degrees per second). */
#define SERVO_VELOCITY_LIMIT 16
/* jacobianControl: joint velocity (1/16 degree per tick) =
 * kp * J^T (CoP forward, 0) >> SERVO_JACOBIAN_SHIFT, J in 0.01 mm/rad and
 * the CoP in 1 mm; 18 = PARAM_GAIN_SHIFT + 14, J's 190 mm/rad with the
 * leg straight being about 2^14 in its units. */
#define SERVO_JACOBIAN_SHIFT 18

/* Waits for the first actuation packet, drives the servos to its
 * positions, sets servoOffset and forceOffset from 25 periods' samples,
 * enables the filters and sets sensors.sysStatus.calibrated. */
void calibration(void);
/* The reference (final position) the controllers pursue; not applied at once. */
void servoRequest(byte i, signed char position);
void initController(void);
/* One tick of the controller actuators.controlType selects. */
void controller(void);

#endif
