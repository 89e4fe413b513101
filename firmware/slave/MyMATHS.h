/* MyMATHS: integer maths for SERVO, TRAJECTORY and DATA. */
#ifndef PHUA_MYMATHS_H
#define PHUA_MYMATHS_H

#include "TYPES.h"

/* The manual's abs: signed int -> unsigned int (16 bits on XC8).  The host
 * compiler knows a C library abs(int); this one has another type, so it is
 * an ordinary function there and the note that says so is silenced. */
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wincompatible-library-redeclaration"
#endif
word abs(short x);
#if defined(__clang__)
#pragma clang diagnostic pop
#endif

/* 100 x sin / cos of an angle in whole degrees (any value), -100..+100,
 * truncated towards zero as the manual's table (docs/control.md, K1). */
signed char seno(short degrees);
signed char coseno(short degrees);

#endif
