/* Test double of PIC2 (fake_pic2.h). */
#include "fake_pic2.h"
#include "PIC2.h"

volatile short servoOffset[N_SERVOS];
volatile word servoMinAdc[N_SERVOS];
volatile byte forceRaw7[N_SPECIAL_SENSORS];
volatile byte forceOffset[N_SPECIAL_SENSORS];
volatile word tickCount;

static word adc[2][N_SERVOS];
static byte force[2][N_SPECIAL_SENSORS];
static signed char command[N_SERVOS];
static long waited;
static int filterOnTick;
static bool pwm;

void fake_pic2_reset(void) {
    byte i;
    for (i = 0; i < N_SERVOS; i++) {
        servoOffset[i] = 0;
        servoMinAdc[i] = 0;
        adc[0][i] = adc[1][i] = 0;
        command[i] = 0;
    }
    for (i = 0; i < N_SPECIAL_SENSORS; i++) {
        forceRaw7[i] = 0;
        forceOffset[i] = 0;
        force[0][i] = force[1][i] = 0;
    }
    tickCount = 0;
    waited = 0;
    filterOnTick = -1;
    pwm = false;
}

void fake_set_servo_adc(int servo, int even, int odd) {
    adc[0][servo] = (word)even;
    adc[1][servo] = (word)odd;
}

void fake_set_force_raw(int sensor, int even, int odd) {
    force[0][sensor] = (byte)even;
    force[1][sensor] = (byte)odd;
}

int fake_servo_offset(int servo) { return servoOffset[servo]; }
int fake_force_offset(int sensor) { return forceOffset[sensor]; }
int fake_command(int servo) { return command[servo]; }
long fake_waited_ms(void) { return waited; }
int fake_ticks(void) { return tickCount; }
int fake_filter_on_tick(void) { return filterOnTick; }
int fake_pwm_on(void) { return pwm; }

void wait(word ms) { waited += ms; }

void waitTick(void) {
    byte i, odd;
    tickCount++;
    odd = (byte)(tickCount & 1);
    for (i = 0; i < N_SERVOS; i++)
        servoMinAdc[i] = adc[odd][i];
    for (i = 0; i < N_SPECIAL_SENSORS; i++)
        forceRaw7[i] = force[odd][i];
}

void servoActuation(byte i, signed char position) { command[i] = position; }

void statusPWM(bool on) { pwm = on; }

void statusFilter(bool on) {
    if (on && filterOnTick < 0)
        filterOnTick = tickCount;
}

signed char limitPosition(short position) {
    if (position > 90)
        return 90;
    if (position < -90)
        return -90;
    return (signed char)position;
}
