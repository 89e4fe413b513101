/* Test double of servoRequest (fake_servo_request.h). */
#include "fake_servo_request.h"
#include "SERVO.h"

static signed char requested[N_SERVOS];

void servoRequest(byte i, signed char position) { requested[i] = position; }

int fake_requested(int servo) { return requested[servo]; }
