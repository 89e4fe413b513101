/* MyMATHS: integer maths for SERVO and TRAJECTORY. */
#ifndef PHUA_MYMATHS_H
#define PHUA_MYMATHS_H

#include "TYPES.h"

word abs(short x); /* the manual: signed int -> unsigned int (16 bits on XC8) */
/* 100 x sin / cos of an angle in whole degrees (any value), -100..+100. */
signed char seno(short degrees);
signed char coseno(short degrees);

#endif
