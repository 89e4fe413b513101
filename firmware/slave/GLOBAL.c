/* GLOBAL: the unit's database and its start-up values. */
#include "GLOBAL.h"

volatile struct_sensors sensors;
volatile struct_actuators actuators;

/* The unit's home positions (degrees): the servos' centres. */
static const signed char homePosition[N_SERVOS] = {0, 0, 0};

void initSensors(void) {
    byte i;
    sensors.sysStatus.pwm = false;
    sensors.sysStatus.filter = false;
    sensors.sysStatus.deadlineError = false;
    sensors.sysStatus.calibrated = false;
    sensors.sysStatus.canError = false;
    for (i = 0; i < N_SERVOS; i++) {
        sensors.sysStatus.motionFin[i] = false;
        sensors.servo[i].position = 0;
        sensors.servo[i].velocity = 0;
        sensors.servo[i].current = 0;
    }
    for (i = 0; i < N_SPECIAL_SENSORS; i++)
        sensors.special[i] = 0;
}

void reinitServo(void) {
    byte i;
    for (i = 0; i < N_SERVOS; i++) {
        actuators.servo[i].position = homePosition[i];
        actuators.servo[i].velocity = 0;
        actuators.servo[i].current = 0;
        actuators.ticks[i] = 0;
    }
}

void initActuators(void) {
    byte i;
    actuators.sysStatus.pwm = true;
    actuators.sysStatus.filter = false;
    for (i = 0; i < N_SERVOS; i++) {
        actuators.control[i].kp = 0;
        actuators.control[i].kd = 0;
        actuators.control[i].ki = 0;
        actuators.control[i].type = false;
    }
    actuators.controlType = NO_CONTROL;
    actuators.received = false;
    reinitServo();
}

void initGlobal(void) {
    initSensors();
    initActuators();
}
