/* MyMATHS: abs and the sine/cosine lookup table (manual, Tabela 15). */
#include "MyMATHS.h"

/* 100 x sin(d) truncated, d = 0..90 degrees: the manual's samples
 * 0, 1, 3, 5, 6, 8 ... 81 -> 98, 82 -> 99, 89 -> 99, 90 -> 100. */
static const signed char sineTable[91] = {
    0,  1,  3,  5,  6,  8,  10, 12, 13, 15, 17, 19, 20, 22, 24, 25, 27, 29, 30, 32, 34, 35, 37,
    39, 40, 42, 43, 45, 46, 48, 50, 51, 52, 54, 55, 57, 58, 60, 61, 62, 64, 65, 66, 68, 69, 70,
    71, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 89, 90, 91, 92, 92,
    93, 93, 94, 95, 95, 96, 96, 97, 97, 97, 98, 98, 98, 99, 99, 99, 99, 99, 99, 99, 99, 100};

word abs(short x)
{
    return x < 0 ? (word)-x : (word)x;
}

/* 0..359.  The remainder (a library division) only for angles outside one
 * turn, which the servos' -90..+90 never need. */
static short reduceAngle(short degrees)
{
    if (degrees >= 360 || degrees <= -360)
        degrees %= 360;
    if (degrees < 0)
        degrees += 360;
    return degrees;
}

/* sin of 0..359 from the first quadrant's table: sin(180 - a) = sin(a),
 * sin(a + 180) = -sin(a). */
static signed char sineOfTurn(short a)
{
    if (a <= 90)
        return sineTable[a];
    if (a <= 180)
        return sineTable[180 - a];
    if (a <= 270)
        return (signed char)-sineTable[a - 180];
    return (signed char)-sineTable[360 - a];
}

signed char seno(short degrees)
{
    return sineOfTurn(reduceAngle(degrees));
}

/* cos(a) = sin(90 - a); a is reduced first so that 90 - a cannot overflow. */
signed char coseno(short degrees)
{
    return sineOfTurn(reduceAngle((short)(90 - reduceAngle(degrees))));
}
