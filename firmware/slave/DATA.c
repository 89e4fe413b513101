/* DATA: the foot's centre of pressure and the leg's Jacobian (manual,
 * Tabelas 12-13). */
#include "DATA.h"
#include "MyMATHS.h"

#define FORCE_ZERO 128

/* Sensor positions in 0.01 mm: front-left, front-right, rear-left,
 * rear-right (Tabela 12, its y read as 62.0 / -62.5 mm: K17), the order of
 * sensors.special. */
static const short sensorX[N_SPECIAL_SENSORS] = {-3250, 3200, -3500, 3400};
static const short sensorY[N_SPECIAL_SENSORS] = {6200, 6200, -6250, -6250};

/* num / den rounded to the nearest, den > 0. */
static short roundedDiv(sdword num, sdword den)
{
    if (num < 0)
        return (short)-((-num + den / 2) / den);
    return (short)((num + den / 2) / den);
}

bool calcCoP(short *x, short *y)
{
    sdword momentX = 0, momentY = 0;
    short total = 0;
    byte i;
    for (i = 0; i < N_SPECIAL_SENSORS; i++) {
        short w = (short)sensors.special[i] - FORCE_ZERO;
        if (w <= 0)
            continue;
        total += w;
        momentX += (sdword)w * sensorX[i];
        momentY += (sdword)w * sensorY[i];
    }
    if (total == 0)
        return false;
    /* 0.01 mm -> 1 mm: a factor 100 more in the divisor (K5). */
    *x = roundedDiv(momentX, (sdword)total * 100);
    *y = roundedDiv(momentY, (sdword)total * 100);
    return true;
}

/* Foot = L1 (sin q1, -cos q1) + L2 (sin q12, -cos q12), q12 = q1 + q2;
 * its derivatives with 100 sin and 100 cos from the table give 0.01 mm/rad. */
void jacobianMatrix(short j[2][2])
{
    short q1 = sensors.servo[0].position;
    short q12 = q1 + sensors.servo[1].position;
    short c12 = (short)LEG_L2_MM * coseno(q12);
    short s12 = (short)LEG_L2_MM * seno(q12);
    j[0][0] = (short)LEG_L1_MM * coseno(q1) + c12;
    j[0][1] = c12;
    j[1][0] = (short)LEG_L1_MM * seno(q1) + s12;
    j[1][1] = s12;
}
