/* TRAJECTORY: velocity control by positions along third-degree polynomials.
 * Call initTrajectory once after calibration, then trajectory() once per
 * tick (PWM period) before controller(). */
#ifndef PHUA_TRAJECTORY_H
#define PHUA_TRAJECTORY_H

#include "GLOBAL.h"

typedef enum { free_traject, normal_traject } enum_trajectType;

/* Holds the positions of the last actuation packet as the references. */
void initTrajectory(void);
/* One tick: a new request (actuators' position or control type different
 * from the running one) computes a new trajectory for actuators.ticks[i]
 * ticks (0: free traject, the position at once) from the current
 * reference; then the step is executed and its position given to
 * servoRequest; sensors.sysStatus.motionFin[i] is set when it has ended. */
void trajectory(void);

#endif
