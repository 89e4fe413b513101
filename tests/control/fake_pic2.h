/* Test double of PIC2 for the SERVO tests: the measurement variables that
 * SERVO reads and writes and the calls it makes, recorded; each waitTick
 * starts a period whose readings the test chose.  Also SERVO's interface
 * with plain types. */
#ifndef CONTROL_FAKE_PIC2_H
#define CONTROL_FAKE_PIC2_H

#ifdef __cplusplus
extern "C" {
#endif

/* The module under test. */
void calibration(void);
void servoRequest(unsigned char i, signed char position);
void initController(void);
void controller(void);

void fake_pic2_reset(void);
/* servoMinAdc[i] / forceRaw7[k] from the period each waitTick starts:
 * `even` on even tick counts, `odd` on odd ones. */
void fake_set_servo_adc(int servo, int even, int odd);
void fake_set_force_raw(int sensor, int even, int odd);
int fake_servo_offset(int servo);
int fake_force_offset(int sensor);
/* The last servoActuation position of servo i. */
int fake_command(int servo);
long fake_waited_ms(void);
int fake_ticks(void);
/* The tick count at statusFilter(true), -1 if it has not come. */
int fake_filter_on_tick(void);
int fake_pwm_on(void);

#ifdef __cplusplus
}
#endif

#endif
