/* TRAJECTORY: velocity control by positions along third-degree polynomials. */
#ifndef PHUA_TRAJECTORY_H
#define PHUA_TRAJECTORY_H

#include "GLOBAL.h"

typedef enum { free_traject, normal_traject } enum_trajectType;

void initTrajectory(void);
/* One tick: a new request (position or control type different from the
 * running one) computes a new trajectory; then the step is executed and its
 * position given to servoRequest. */
void trajectory(void);

#endif
