/* USART (master): buffers, the inter-byte timer and the replies to the
 * PC's commands (docs/master-firmware.md). */
#include <xc.h>

#include "CAN.h"
#include "PIC.h"
#include "USART.h"
#include "protocol.h"
#include "serial_protocol.h"

#define TXSTA_INIT (0x20 | SERIAL_BRGH << 2) /* TXEN, BRGH, asynchronous, 8 bits */
#define RCSTA_INIT 0x90 /* SPEN, CREN, 8 bits */

/* Timer0, 16 bits at 1:8: RX_GAP_MS = 50 ms = 500 000 Tcy = 62 500 counts
 * up to the overflow. */
#define T0CON_STOPPED 0x02 /* 16-bit, Fosc/4, prescaler 1:8 */
#define T0CON_RUNNING 0x82
#define GAP_COUNTS (RX_GAP_MS * TCY_PER_MS / 8)
#define GAP_START ((word)(65536UL - GAP_COUNTS))
#if GAP_COUNTS > 65535
#error "RX_GAP_MS too long for Timer0 at 1:8"
#endif

static byte rxBuf[SERIAL_FRAME_BYTES], rxCount;
static byte extBuf[SERIAL_FRAME_BYTES], extCount;
static byte txBuf[SERIAL_FRAME_BYTES], txNext, txLength;

void usartInit(void) {
    usartResetRxBuff();
    usartResetTxBuff();
    SPBRG = SERIAL_SPBRG;
    TXSTA = TXSTA_INIT;
    RCSTA = RCSTA_INIT;
    T0CON = T0CON_STOPPED;
    PIE1bits.RCIE = 1;
    INTCONbits.TMR0IE = 1;
}

bool usartStreamMode(void) { return rxCount != 0; }

byte usartStoreRx(byte b) {
    if (rxCount < SERIAL_FRAME_BYTES)
        rxBuf[rxCount++] = b;
    return rxCount;
}

byte usartGetTx(void) {
    byte b = txBuf[txNext++];
    if (txNext == txLength)
        PIE1bits.TXIE = 0;
    return b;
}

bool usartSending(void) { return txNext != txLength; }

void usartResetRxBuff(void) {
    byte i;
    for (i = 0; i < SERIAL_FRAME_BYTES; i++)
        rxBuf[i] = 0;
    rxCount = 0;
}

void usartResetTxBuff(void) {
    byte i;
    for (i = 0; i < SERIAL_FRAME_BYTES; i++)
        txBuf[i] = 0;
    txNext = 0;
    txLength = 0;
}

void usartStore2extBuff(byte b) {
    if (extCount < SERIAL_FRAME_BYTES)
        extBuf[extCount++] = b;
}

/* A command cut short keeps zeros where its bytes never came. */
void usartTakeFrame(void) {
    byte i;
    extCount = 0;
    for (i = 0; i < SERIAL_FRAME_BYTES; i++)
        usartStore2extBuff(rxBuf[i]);
    usartResetRxBuff();
}

/* Writing TMR0L loads TMR0H's buffer and clears the prescaler. */
void usartGapStart(void) {
    T0CON = T0CON_STOPPED;
    TMR0H = (byte)(GAP_START >> 8);
    TMR0L = (byte)GAP_START;
    INTCONbits.TMR0IF = 0;
    T0CON = T0CON_RUNNING;
}

void usartGapStop(void) {
    T0CON = T0CON_STOPPED;
    INTCONbits.TMR0IF = 0;
}

/* TXIF is set while TXREG is empty, so the interrupt comes at once. */
static void startTx(void) {
    txNext = 0;
    txLength = SERIAL_FRAME_BYTES;
    PIE1bits.TXIE = 1;
}

void usartSendTestMsg(void) {
    txBuf[0] = TEST_MSG_0;
    txBuf[1] = TEST_MSG_1;
    txBuf[2] = TEST_MSG_2;
    txBuf[3] = TEST_MSG_3;
    txBuf[4] = TEST_MSG_4;
    txBuf[5] = TEST_MSG_5;
    startTx();
}

void usartSendStatus(byte status) {
    byte i;
    txBuf[MSG_CODE] = status;
    for (i = MSG_SCU; i < SERIAL_FRAME_BYTES; i++)
        txBuf[i] = extBuf[i];
    startTx();
}

/* ---- Commands ---- */

static byte commandScu(void) { return extBuf[MSG_SCU]; }

static const byte noValues[PROTO_N_SERVOS] = {0, 0, 0};
/* CONTROL_KI, CONTROL_KP, CONTROL_KD: the manual's order, onto protocol.h's. */
static const byte gainParam[3] = {PARAM_KI, PARAM_KP, PARAM_KD};

/* Read-and-clear: the reply carries what was seen since the last one. */
static void readCanStat(void) {
    txBuf[MSG_CODE] = CMD_READCANSTAT;
    canReadStatus(txBuf);
    startTx();
    canClearStatus();
}

static void pollSensors1(void) {
    canSetParam(commandScu(), PARAM_POLL, noValues);
    canSendMsg(commandScu(), 1);
}

static void readJoint(void) {
    byte param = extBuf[MSG_PARAM];
    if (commandScu() >= SERIAL_SCU_COUNT || param > JOINT_CURRENT)
        usartSendStatus(MESSAGE_INVREQ);
    else if (param == JOINT_VELOCITY)
        pollSensors1();
    else
        canSendMsg(commandScu(), 0);
}

static void readSpecial(void) {
    if (commandScu() >= SERIAL_SCU_COUNT)
        usartSendStatus(MESSAGE_INVREQ);
    else
        pollSensors1();
}

static bool positionsValid(void) {
    byte i;
    for (i = 0; i < PROTO_N_SERVOS; i++) {
        signed char p = (signed char)extBuf[MSG_D1 + i];
        if (p < APPLY_POSITION_MIN || p > APPLY_POSITION_MAX)
            return false;
    }
    return true;
}

static void applyJoint(void) {
    byte param = extBuf[MSG_PARAM];
    if (commandScu() >= SERIAL_SCU_COUNT || param > APPLY_DURATION ||
        (param == APPLY_POSITION && !positionsValid())) {
        usartSendStatus(MESSAGE_INVREQ);
        return;
    }
    canSetJoint(commandScu(), param, &extBuf[MSG_D1]);
    canSendMsg(commandScu(), 0);
}

/* CONTROL_ON: each servo's PID on when its value is not 0, and the unit's
 * control type the one non-zero value (NO_CONTROL when all are 0); two
 * different non-zero values are invalid.  The PID flags go first (actuation
 * packet 1), the type then with actuation packet 0 (usartSendAnswer). */
static void controlOn(void) {
    byte on[PROTO_N_SERVOS];
    byte type = NO_CONTROL;
    byte i;
    for (i = 0; i < PROTO_N_SERVOS; i++) {
        byte v = extBuf[MSG_D1 + i];
        if (v > CONTROL_ON_MAX || (v != 0 && type != NO_CONTROL && v != type)) {
            usartSendStatus(MESSAGE_INVREQ);
            return;
        }
        if (v != 0)
            type = v;
        on[i] = v != 0;
    }
    canSetParam(commandScu(), PARAM_PIDON, on);
    canSetControlType(commandScu(), type);
    canSendMsg(commandScu(), 1);
}

static void applyControl(void) {
    byte param = extBuf[MSG_PARAM];
    if (commandScu() >= SERIAL_SCU_COUNT || param > CONTROL_ON) {
        usartSendStatus(MESSAGE_INVREQ);
    } else if (param == CONTROL_ON) {
        controlOn();
    } else {
        canSetParam(commandScu(), gainParam[param], &extBuf[MSG_D1]);
        canSendMsg(commandScu(), 1);
    }
}

void usartProcessMsg(void) {
    switch (extBuf[MSG_CODE]) {
    case CMD_TEST: usartSendTestMsg(); break;
    case CMD_READCANSTAT: readCanStat(); break;
    case CMD_READJOINT: readJoint(); break;
    case CMD_READSPECIAL: readSpecial(); break;
    case CMD_APPLYJOINT: applyJoint(); break;
    case CMD_APPLYCONTROL: applyControl(); break;
    case MESSAGE_ERROR: startTx(); break; /* the last reply, kept in txBuf */
    default: usartSendStatus(MESSAGE_RXERROR); break; /* most likely a frame out of step */
    }
}

/* ---- Answers ---- */

/* State from the latest sensor packet 0 (0 before the first). */
static void sendJoint(void) {
    byte scu = commandScu();
    byte param = extBuf[MSG_PARAM];
    const byte *s0 = canSensor(scu, 0);
    const byte *v = param == JOINT_VELOCITY ? canSensor(scu, 1) + SENS1_VEL(0)
                    : param == JOINT_POSITION ? s0 + SENS0_POS(0)
                                              : s0 + SENS0_CURRENT(0);
    byte i;
    txBuf[MSG_CODE] = CMD_READJOINT;
    txBuf[1] = (byte)(param << READJOINT_PARAM_SHIFT | scu);
    txBuf[2] = s0[SENS0_STATE];
    for (i = 0; i < PROTO_N_SERVOS; i++)
        txBuf[3 + i] = v[i];
    startTx();
}

static void sendSpecial(void) {
    const byte *s1 = canSensor(commandScu(), 1);
    byte i;
    txBuf[MSG_CODE] = CMD_READSPECIAL;
    txBuf[1] = commandScu();
    for (i = 0; i < PROTO_N_SPECIAL; i++)
        txBuf[2 + i] = s1[SENS1_SPECIAL(i)];
    startTx();
}

void usartSendAnswer(byte packet) {
    byte code = extBuf[MSG_CODE];
    if (code == CMD_READJOINT)
        sendJoint();
    else if (code == CMD_READSPECIAL)
        sendSpecial();
    else if (code == CMD_APPLYCONTROL && extBuf[MSG_PARAM] == CONTROL_ON && packet == 1)
        canSendMsg(commandScu(), 0); /* the control type, after the PID flags */
    else
        usartSendStatus(MESSAGE_SUCESS);
}
