/* Test double of the slave's database and servoRequest (fake_database.h). */
#include "fake_database.h"
#include "DATA.h"
#include "MyMATHS.h"
#include "SERVO.h"
#include "TRAJECTORY.h"

volatile struct_sensors sensors;
volatile struct_actuators actuators;
static signed char requested[N_SERVOS];

void servoRequest(byte i, signed char position)
{
    requested[i] = position;
}

void fake_reset(void)
{
    static const struct_sensors noSensors;
    static const struct_actuators noActuators;
    byte i;
    sensors = noSensors;
    actuators = noActuators;
    for (i = 0; i < N_SERVOS; i++)
        requested[i] = 0;
}

unsigned fake_abs(short x)
{
    return abs(x);
}

void fake_set_special(int sensor, int value)
{
    sensors.special[sensor] = (unsigned char)value;
}

void fake_set_angles(int hip_deg, int knee_deg)
{
    sensors.servo[0].position = (signed char)hip_deg;
    sensors.servo[1].position = (signed char)knee_deg;
}

void fake_request(int servo, int position, int ticks, int control_type)
{
    actuators.servo[servo].position = (signed char)position;
    actuators.ticks[servo] = (byte)ticks;
    actuators.controlType = (byte)control_type;
}

int fake_requested(int servo)
{
    return requested[servo];
}

int fake_motion_fin(int servo)
{
    return sensors.sysStatus.motionFin[servo];
}

int fake_cop(int *x, int *y)
{
    short sx = 0, sy = 0;
    bool loaded = calcCoP(&sx, &sy);
    *x = sx;
    *y = sy;
    return loaded;
}

void fake_jacobian(int j[2][2])
{
    short s[2][2];
    byte r, c;
    jacobianMatrix(s);
    for (r = 0; r < 2; r++)
        for (c = 0; c < 2; c++)
            j[r][c] = s[r][c];
}
