/* Test double of the slave's database (fake_database.h). */
#include "fake_database.h"
#include "DATA.h"
#include "MyMATHS.h"

volatile struct_sensors sensors;
volatile struct_actuators actuators;

void fake_reset(void) {
    static const struct_sensors noSensors;
    static const struct_actuators noActuators;
    sensors = noSensors;
    actuators = noActuators;
}

unsigned fake_abs(short x) { return abs(x); }

void fake_set_special(int sensor, int value) { sensors.special[sensor] = (unsigned char)value; }

void fake_set_angles(int hip_deg, int knee_deg) {
    sensors.servo[0].position = (signed char)hip_deg;
    sensors.servo[1].position = (signed char)knee_deg;
}

void fake_request(int servo, int position, int ticks, int control_type) {
    actuators.servo[servo].position = (signed char)position;
    actuators.ticks[servo] = (byte)ticks;
    actuators.controlType = (byte)control_type;
    actuators.received = true;
}

void fake_set_measured(int servo, int position) { sensors.servo[servo].position = (signed char)position; }

void fake_set_gains(int servo, int kp, int ki, int kd, int pid_on) {
    actuators.control[servo].kp = (byte)kp;
    actuators.control[servo].ki = (byte)ki;
    actuators.control[servo].kd = (byte)kd;
    actuators.control[servo].type = pid_on ? true : false;
}

int fake_calibrated(void) { return sensors.sysStatus.calibrated; }

int fake_motion_fin(int servo) { return sensors.sysStatus.motionFin[servo]; }

int fake_cop(int *x, int *y) {
    short sx = 0, sy = 0;
    bool loaded = calcCoP(&sx, &sy);
    *x = sx;
    *y = sy;
    return loaded;
}

void fake_jacobian(int j[2][2]) {
    short s[2][2];
    byte r, c;
    jacobianMatrix(s);
    for (r = 0; r < 2; r++)
        for (c = 0; c < 2; c++)
            j[r][c] = s[r][c];
}
