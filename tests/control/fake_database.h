/* Test double: the slave database (GLOBAL) that MyMATHS, DATA, TRAJECTORY
 * and SERVO use, reached from C++ through plain types (the firmware's
 * TYPES.h defines its own bool, which C++ cannot include). */
#ifndef CONTROL_FAKE_DATABASE_H
#define CONTROL_FAKE_DATABASE_H

#ifdef __cplusplus
extern "C" {
#endif

/* The modules under test. */
signed char seno(short degrees);
signed char coseno(short degrees);
void initTrajectory(void);
void trajectory(void);

/* Zeroes the database and the recorded requests. */
void fake_reset(void);
unsigned fake_abs(short x);
void fake_set_special(int sensor, int value);
void fake_set_angles(int hip_deg, int knee_deg);
/* The master's request for servo i: actuators.servo[i].position, ticks[i],
 * controlType; actuators.received. */
void fake_request(int servo, int position, int ticks, int control_type);
/* sensors.servo[i].position, the measured angle. */
void fake_set_measured(int servo, int position);
/* actuators.control[i]: gains in 1/16, PID on. */
void fake_set_gains(int servo, int kp, int ki, int kd, int pid_on);
int fake_motion_fin(int servo);
int fake_calibrated(void);
/* calcCoP and jacobianMatrix with int results; fake_cop returns calcCoP's flag. */
int fake_cop(int *x, int *y);
void fake_jacobian(int j[2][2]);

#ifdef __cplusplus
}
#endif

#endif
