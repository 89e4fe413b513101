/* DATA: centre of pressure from the foot force sensors and the leg's Jacobian. */
#ifndef PHUA_DATA_H
#define PHUA_DATA_H

#include "GLOBAL.h"

/* Centre of pressure in mm (x forward, y left) from sensors.special;
 * false when the foot carries no load. */
bool calcCoP(short *x_mm, short *y_mm);
/* The 2x2 Jacobian of the foot position (mm) with respect to the hip and
 * knee angles (degrees), times 100 per radian, at the measured angles. */
void jacobianMatrix(short j[2][2]);

#endif
