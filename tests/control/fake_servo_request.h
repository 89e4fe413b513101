/* Test double of SERVO's servoRequest for the TRAJECTORY tests: it records
 * the position TRAJECTORY gives each servo. */
#ifndef CONTROL_FAKE_SERVO_REQUEST_H
#define CONTROL_FAKE_SERVO_REQUEST_H

#ifdef __cplusplus
extern "C" {
#endif

/* The last position TRAJECTORY gave servoRequest for servo i. */
int fake_requested(int servo);

#ifdef __cplusplus
}
#endif

#endif
