/* GLOBAL: the unit's sensor and actuator database, shared by the main loop
 * (controllers, trajectories) and the interrupt routines (measurement in
 * highISR, CAN in lowISR). */
#ifndef PHUA_GLOBAL_H
#define PHUA_GLOBAL_H

#include "TYPES.h"
#include "protocol.h"

#define N_SERVOS PROTO_N_SERVOS
#define N_SPECIAL_SENSORS PROTO_N_SPECIAL

struct servo {
    signed char position; /* degrees, -90..+90 */
    signed char velocity; /* sensors: degrees per second / PROTO_VEL_UNIT_DEG_S;
                             actuators: trajectory duration in ticks (0 = free) */
    byte current;         /* 0..100 (sensors only) */
};

typedef struct {
    struct {
        bool pwm;
        bool filter;
        bool deadlineError;
        bool motionFin[N_SERVOS];
        bool calibrated;
        bool canError;
    } sysStatus;
    struct servo servo[N_SERVOS];
    unsigned char special[N_SPECIAL_SENSORS];
} struct_sensors;
extern volatile struct_sensors sensors;

typedef struct {
    struct {
        bool pwm;
        bool filter;
    } sysStatus;
    struct {
        byte kp, kd, ki;
        bool type; /* PID on */
    } control[N_SERVOS];
    struct servo servo[N_SERVOS];
    byte ticks[N_SERVOS];  /* requested trajectory durations (ticks of 20 ms) */
    byte controlType;      /* PARAM_CONTROLON of the last actuation packet 0 */
    bool received;         /* an actuation packet 0 has arrived since start-up */
} struct_actuators;
extern volatile struct_actuators actuators;

void initGlobal(void);
void initSensors(void);
void initActuators(void);
void reinitServo(void); /* references back to the home positions */

#endif
