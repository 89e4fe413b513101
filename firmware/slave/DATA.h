/* DATA: centre of pressure from the foot force sensors and the leg's Jacobian.
 * Frames (docs/control.md, K5-K6): the foot's sensor frame as the manual
 * gives its positions, x towards the right sensors, y towards the front
 * ones; the leg's plane as plant/leg.h, x forward, y up, hip and knee
 * angles 0/0 hanging straight down, positive counter-clockwise, the knee's
 * angle relative to the upper link. */
#ifndef PHUA_DATA_H
#define PHUA_DATA_H

#include "GLOBAL.h"

/* Centre of pressure in 1 mm in the sensor frame, weights
 * sensors.special - 128 (the calibrated zero; negative ones count 0);
 * false when the foot carries no load. */
bool calcCoP(short *x, short *y);
/* The 2x2 Jacobian d(foot x, y)/d(hip, knee) of the leg at the measured
 * angles sensors.servo[0..1].position, in 0.01 mm per radian:
 * j[0][k] = d x / d q_k, j[1][k] = d y / d q_k. */
void jacobianMatrix(short j[2][2]);

#define LEG_L1_MM 95 /* hip to knee */
#define LEG_L2_MM 95 /* knee to foot */

#endif
