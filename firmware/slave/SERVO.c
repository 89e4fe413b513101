/* SERVO: calibration and the controllers (manual, Modulo SERVO;
 * docs/control.md, K7-K14). */
#include "SERVO.h"
#include "DATA.h"
#include "PIC2.h"

#define CALIBRATION_SETTLE_MS 2000
#define CALIBRATION_SAMPLES 25
/* Periods with the new offsets before the filters start, so that the
 * median's history holds calibrated readings, not the uncalibrated ones
 * (nor one spoilt by the ISR reading an offset half written). */
#define FILTER_HISTORY_TICKS 3
#define FORCE_ZERO 128
/* PID commands and balance offsets are kept in 1/16 degree. */
#define FRACTION_SHIFT 4
#define ONE16 (1 << FRACTION_SHIFT)
#define COMMAND16_LIMIT (90 * ONE16)

static signed char reference[N_SERVOS]; /* servoRequest's positions */
static signed char lastCommand[N_SERVOS]; /* what servoActuation got last */
static short command16[N_SERVOS];       /* PID output u(k), 1/16 degree */
static short error1[N_SERVOS], error2[N_SERVOS]; /* e(k-1), e(k-2) */
static short offset16[N_SERVOS];        /* balance: integrated velocity */
static byte activeType;                 /* the controller the state belongs to */

/* b = pos - m * mean ADC with m = SERVO_ADC_SLOPE / 256 and mean = sum / 25,
 * truncated as PIC2's position law truncates m * adc: a steady line then
 * reads pos exactly. */
static short servoOffsetFrom(signed char position, word adcSum)
{
    dword scaled = (dword)adcSum * SERVO_ADC_SLOPE / CALIBRATION_SAMPLES;
    return (short)(position - (short)(scaled >> 8));
}

/* offset = 128 - mean 7-bit reading (rounded): 1..128, so that the
 * unloaded reading plus the offset is 128 and any reading 0..127 plus the
 * offset stays within 1..255. */
static byte forceOffsetFrom(word rawSum)
{
    word mean = (rawSum + CALIBRATION_SAMPLES / 2) / CALIBRATION_SAMPLES;
    return (byte)(FORCE_ZERO - mean);
}

/* 25 periods of samples of every servo line and force sensor. */
static void sampleCalibration(word servoSum[N_SERVOS], word forceSum[N_SPECIAL_SENSORS])
{
    byte i, k;
    for (i = 0; i < N_SERVOS; i++)
        servoSum[i] = 0;
    for (i = 0; i < N_SPECIAL_SENSORS; i++)
        forceSum[i] = 0;
    for (k = 0; k < CALIBRATION_SAMPLES; k++) {
        waitTick();
        for (i = 0; i < N_SERVOS; i++)
            servoSum[i] += servoMinAdc[i];
        for (i = 0; i < N_SPECIAL_SENSORS; i++)
            forceSum[i] += forceRaw7[i];
    }
}

void calibration(void)
{
    signed char target[N_SERVOS];
    word servoSum[N_SERVOS], forceSum[N_SPECIAL_SENSORS];
    byte i;
    while (!actuators.received)
        ;
    statusFilter(false);
    statusPWM(true);
    for (i = 0; i < N_SERVOS; i++) {
        target[i] = actuators.servo[i].position;
        servoActuation(i, target[i]);
        lastCommand[i] = target[i];
    }
    for (i = 0; i < N_SPECIAL_SENSORS; i++)
        forceOffset[i] = 0;
    wait(CALIBRATION_SETTLE_MS);
    sampleCalibration(servoSum, forceSum);
    for (i = 0; i < N_SERVOS; i++)
        servoOffset[i] = servoOffsetFrom(target[i], servoSum[i]);
    for (i = 0; i < N_SPECIAL_SENSORS; i++)
        forceOffset[i] = forceOffsetFrom(forceSum[i]);
    for (i = 0; i < FILTER_HISTORY_TICKS; i++)
        waitTick();
    statusFilter(true);
    sensors.sysStatus.calibrated = true;
}

void servoRequest(byte i, signed char position)
{
    reference[i] = position;
}

static void actuate(byte i, signed char position)
{
    lastCommand[i] = position;
    servoActuation(i, position);
}

/* Bumpless start of a controller: the PID's u and the balance offsets
 * continue from the last command, the PID's past errors from the present. */
static void resetState(byte i)
{
    short e = reference[i] - sensors.servo[i].position;
    command16[i] = (short)(lastCommand[i] * ONE16);
    offset16[i] = (short)((lastCommand[i] - reference[i]) * ONE16);
    error1[i] = e;
    error2[i] = e;
}

static void enterController(byte type)
{
    byte i;
    activeType = type;
    for (i = 0; i < N_SERVOS; i++)
        resetState(i);
}

void initController(void)
{
    enterController(actuators.controlType);
}

static short clamp16(sdword v)
{
    if (v > COMMAND16_LIMIT)
        return COMMAND16_LIMIT;
    if (v < -COMMAND16_LIMIT)
        return -COMMAND16_LIMIT;
    return (short)v;
}

/* 1/16 degree to whole degrees, rounded (arithmetic shift, as XC8 does). */
static signed char wholeDegrees(short v16)
{
    return limitPosition((short)((v16 + ONE16 / 2) >> FRACTION_SHIFT));
}

static void openloopControl(void)
{
    byte i;
    for (i = 0; i < N_SERVOS; i++)
        actuate(i, reference[i]);
}

/* Incremental PID (manual Fig. 8), gains in 1/16:
 * u(k) = u(k-1) + kp (e(k) - e(k-1)) + ki e(k) + kd (e(k) - 2 e(k-1) + e(k-2)). */
static void pidStep(byte i)
{
    short e = reference[i] - sensors.servo[i].position;
    sdword du = (sdword)actuators.control[i].kp * (e - error1[i]) +
                (sdword)actuators.control[i].ki * e +
                (sdword)actuators.control[i].kd * (e - 2 * error1[i] + error2[i]);
    error2[i] = error1[i];
    error1[i] = e;
    command16[i] = clamp16(command16[i] + du);
    actuate(i, wholeDegrees(command16[i]));
}

/* Servos whose PID is off run open loop and keep the PID state bumpless. */
static void locomotionControl(void)
{
    byte i;
    for (i = 0; i < N_SERVOS; i++) {
        if (actuators.control[i].type) {
            pidStep(i);
        } else {
            actuate(i, reference[i]);
            resetState(i);
        }
    }
}

/* A velocity (1/16 degree per tick), limited to +-SERVO_VELOCITY_LIMIT,
 * integrated into an offset added to the reference. */
static void applyVelocity(byte i, short v16)
{
    if (v16 > SERVO_VELOCITY_LIMIT)
        v16 = SERVO_VELOCITY_LIMIT;
    else if (v16 < -SERVO_VELOCITY_LIMIT)
        v16 = -SERVO_VELOCITY_LIMIT;
    offset16[i] = clamp16((sdword)offset16[i] + v16);
    actuate(i, wholeDegrees((short)(reference[i] * ONE16 + offset16[i])));
}

/* The CoP's forward coordinate (sensor y, 1 mm), 0 when unloaded. */
static short copForward(void)
{
    short x, y;
    if (!calcCoP(&x, &y))
        return 0;
    return y;
}

/* Proportional: the hip turns the foot towards the CoP (forward for a CoP
 * ahead of the foot's centre), which with the foot on the ground moves the
 * hip back over it: hip velocity = kp * CoP forward, in 1/16 degree per
 * tick per mm times 1/16. */
static void reactionControl(void)
{
    short cop = copForward();
    sdword v = ((sdword)actuators.control[0].kp * cop) >> PARAM_GAIN_SHIFT;
    byte i;
    applyVelocity(0, (short)v);
    for (i = 1; i < N_SERVOS; i++)
        applyVelocity(i, 0);
}

/* Jacobian transpose: joint velocities kp_k * J^T (CoP forward, 0) move the
 * foot towards the CoP in the leg's plane, and stay defined with the knee
 * straight, where J is singular. */
static void jacobianControl(void)
{
    short cop = copForward();
    short j[2][2];
    byte k;
    jacobianMatrix(j);
    for (k = 0; k < 2; k++) {
        sdword v = (sdword)actuators.control[k].kp * j[0][k] * cop;
        applyVelocity(k, (short)(v >> SERVO_JACOBIAN_SHIFT));
    }
    applyVelocity(2, 0);
}

void controller(void)
{
    byte type = actuators.controlType;
    if (type != activeType)
        enterController(type);
    switch (type) {
    case LOCOMOTION_CONTROL:
        locomotionControl();
        break;
    case REACTION_CONTROL:
        reactionControl();
        break;
    case BALANCE_CONTROL:
        jacobianControl();
        break;
    default:
        openloopControl();
        break;
    }
}
