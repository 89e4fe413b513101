/* CAN (slave): packets between the master and this unit's database. */
#include <xc.h>

#include "CAN.h"
#include "CANdrivers.h"
#include "GLOBAL.h"
#include "PIC2.h"
#include "slave_pins.h"

/* COMSTAT bits */
#define COMSTAT_RXBP 0x08
#define COMSTAT_TXBP 0x10
#define COMSTAT_TXBO 0x20

static byte scu;
static byte sequence[2];   /* of the last actuation packet 0 and 1, echoed */
static volatile bool errorQueued; /* a sensor packet 0 with STATE_CAN_ERROR waits to be sent */
static bool errorReported;         /* ... and has gone out */

byte scuAddress(void) { return (byte)((PORTA & PIN_SCU_ID_MASK) >> PIN_SCU_ID_SHIFT); }

void initCan(void) {
    CANConfig config;
    byte f;
    scu = scuAddress();
    config.brgcon1 = CAN_BRGCON1_1MBIT_AT(_XTAL_FREQ);
    config.brgcon2 = CAN_BRGCON2_1MBIT;
    config.brgcon3 = CAN_BRGCON3_1MBIT;
    config.mask[0] = PROTO_ID_MASK;
    config.mask[1] = PROTO_ID_MASK;
    config.filter[0] = PROTO_ID(PROTO_KIND_ACT0, scu);
    config.filter[1] = PROTO_ID(PROTO_KIND_ACT0, scu);
    for (f = 2; f < 6; f++)
        config.filter[f] = PROTO_ID(PROTO_KIND_ACT1, scu);
    myCANInitialize(&config);
    IPR3bits.RXB0IP = 0;
    IPR3bits.RXB1IP = 0;
    PIE3bits.RXB0IE = 1;
    PIE3bits.RXB1IE = 1;
    INTCONbits.GIEL = 1;
}

static void applyActuation0(const byte *d) {
    byte flags = d[ACT0_FLAGS];
    byte i;
    actuators.controlType = flags & ACT0_CONTROL_MASK;
    actuators.sysStatus.pwm = (flags & ACT0_PWM_ON) ? true : false;
    actuators.sysStatus.filter = (flags & ACT0_FILTER_ON) ? true : false;
    for (i = 0; i < N_SERVOS; i++) {
        actuators.servo[i].position = limitPosition((signed char)d[ACT0_POS(i)]);
        actuators.ticks[i] = d[ACT0_TICKS(i)];
    }
    if (flags & ACT0_REINIT)
        reinitServo();
    statusPWM(actuators.sysStatus.pwm);
    /* Calibration averages raw readings; the master's filter choice waits
     * for its end. */
    if (sensors.sysStatus.calibrated)
        statusFilter(actuators.sysStatus.filter);
    actuators.received = true;
}

static void applyActuation1(const byte *d) {
    byte i;
    for (i = 0; i < N_SERVOS; i++) {
        byte v = d[ACT1_VALUE(i)];
        switch (d[ACT1_PARAM]) {
        case PARAM_KP: actuators.control[i].kp = v; break;
        case PARAM_KI: actuators.control[i].ki = v; break;
        case PARAM_KD: actuators.control[i].kd = v; break;
        case PARAM_PIDON: actuators.control[i].type = v ? true : false; break;
        case PARAM_POLL: /* sets nothing: lowISR answers with sensor packet 1 */
        default: break;
        }
    }
}

bool receiveCanMessage(byte packet) {
    CANMessage msg;
    bool got = packet ? myCANReceiveMessage1(&msg) : myCANReceiveMessage0(&msg);
    if (!got || msg.dlc != PROTO_DLC)
        return false;
    if (packet) {
        applyActuation1(msg.data);
        sequence[1] = msg.data[ACT1_SEQ];
    } else {
        applyActuation0(msg.data);
        sequence[0] = msg.data[ACT0_SEQ];
    }
    return true;
}

static byte stateBits(void) {
    byte s = 0;
    byte i;
    if (sensors.sysStatus.pwm) s |= STATE_PWM;
    if (sensors.sysStatus.filter) s |= STATE_FILTER;
    if (sensors.sysStatus.deadlineError) s |= STATE_DEADLINE_ERROR;
    for (i = 0; i < N_SERVOS; i++)
        if (sensors.sysStatus.motionFin[i]) s |= STATE_MOTION_FIN(i);
    if (sensors.sysStatus.calibrated) s |= STATE_CALIBRATED;
    if (sensors.sysStatus.canError) {
        s |= STATE_CAN_ERROR;
        errorQueued = true;
    }
    return s;
}

static void fillSensor0(byte *d) {
    byte i;
    d[SENS0_STATE] = stateBits();
    for (i = 0; i < N_SERVOS; i++) {
        d[SENS0_POS(i)] = (byte)sensors.servo[i].position;
        d[SENS0_CURRENT(i)] = sensors.servo[i].current;
    }
    d[SENS0_SEQ] = sequence[0];
}

static void fillSensor1(byte *d) {
    byte i;
    for (i = 0; i < N_SERVOS; i++)
        d[SENS1_VEL(i)] = (byte)sensors.servo[i].velocity;
    for (i = 0; i < N_SPECIAL_SENSORS; i++)
        d[SENS1_SPECIAL(i)] = sensors.special[i];
    d[SENS1_SEQ] = sequence[1];
}

void sendCanMessage(byte packet) {
    CANMessage msg;
    msg.dlc = PROTO_DLC;
    if (packet) {
        msg.id = PROTO_ID(PROTO_KIND_SENS1, scu);
        fillSensor1(msg.data);
    } else {
        msg.id = PROTO_ID(PROTO_KIND_SENS0, scu);
        fillSensor0(msg.data);
    }
    myCANSendMessage(&msg);
}

#define TXREQ_BIT 0x08

static bool txPending(void) { return ((TXB0CON | TXB1CON | TXB2CON) & TXREQ_BIT) ? true : false; }

/* canError stays set until a sensor packet 0 carrying it has gone out and
 * the module is error-active again, so the master learns of a passing
 * fault even if that packet was aborted (F21).  Bus-off: the module leaves
 * it by itself after 128 x 11 recessive bits; aborting what is pending
 * keeps it from sending stale sensor packets then. */
void checkCan(void) {
    byte status = COMSTAT;
    if (status & COMSTAT_TXBO) {
        CANCONbits.ABAT = 1;
        CANCONbits.ABAT = 0;
        errorQueued = false;
    } else if (errorQueued && !txPending()) {
        errorQueued = false;
        errorReported = true;
    }
    if (status & (COMSTAT_TXBO | COMSTAT_TXBP | COMSTAT_RXBP)) {
        sensors.sysStatus.canError = true;
    } else if (errorReported) {
        sensors.sysStatus.canError = false;
        errorReported = false;
    }
}
