/* CAN (master): requests to the slave units, their answers and the
 * master's CAN error state (docs/master-firmware.md). */
#include <xc.h>

#include "CAN.h"
#include "CANdrivers.h"
#include "PIC.h"
#include "protocol.h"
#include "serial_protocol.h"

/* COMSTAT bits */
#define COMSTAT_RXBP 0x08
#define COMSTAT_TXBP 0x10
#define COMSTAT_TXBO 0x20

/* Acceptance: the identifier's SCU bits do not count, so RXB0 takes every
 * unit's sensor packet 0 and RXB1 every sensor packet 1. */
#define ANY_SCU_MASK (PROTO_ID_MASK & ~7)

/* Timer1 at 1:1 from Fosc/4, RD16: CAN_ANSWER_MS = 20 000 Tcy to the
 * overflow. */
#define T1CON_STOPPED 0x80
#define T1CON_RUNNING 0x81
#define ANSWER_TCY (CAN_ANSWER_MS * TCY_PER_MS)
#define ANSWER_START ((word)(65536UL - ANSWER_TCY))
#if ANSWER_TCY > 65535
#error "CAN_ANSWER_MS too long for Timer1 at 1:1"
#endif

#define PAYLOAD (PROTO_DLC - 1) /* the bytes before the sequence number */
#if ACT0_SEQ != PAYLOAD || ACT1_SEQ != PAYLOAD || SENS0_SEQ != PAYLOAD || SENS1_SEQ != PAYLOAD
#error "every packet's sequence number is its last byte"
#endif

typedef struct {
    byte act[2][PAYLOAD];  /* the next actuation packets 0 and 1, bytes 0..6 */
    byte sens[2][PROTO_DLC]; /* the last sensor packets 0 and 1 */
} ScuRecord;

static ScuRecord db[PROTO_N_SCU];
static CANMessage request;   /* the outstanding request, sent again on a timeout */
static byte requestScu, requestPacket, tries;
static bool waiting;
static byte sequence;        /* of the next actuation packet */
static byte alive;           /* bit n: SCU n answered its last request */
static byte comstatSeen;     /* COMSTAT bits since the last canClearStatus */

static void initDatabase(void) {
    byte scu;
    for (scu = 0; scu < PROTO_N_SCU; scu++)
        db[scu].act[0][ACT0_FLAGS] = ACT0_PWM_ON | ACT0_FILTER_ON | NO_CONTROL;
}

void canInit(void) {
    CANConfig config;
    byte f;
    config.brgcon1 = CAN_BRGCON1_1MBIT;
    config.brgcon2 = CAN_BRGCON2_1MBIT;
    config.brgcon3 = CAN_BRGCON3_1MBIT;
    config.mask[0] = ANY_SCU_MASK;
    config.mask[1] = ANY_SCU_MASK;
    config.filter[0] = PROTO_ID(PROTO_KIND_SENS0, 0);
    config.filter[1] = PROTO_ID(PROTO_KIND_SENS0, 0);
    for (f = 2; f < 6; f++)
        config.filter[f] = PROTO_ID(PROTO_KIND_SENS1, 0);
    initDatabase();
    TRISBbits.TRISB2 = 0; /* CANTX */
    myCANInitialize(&config);
    T1CON = T1CON_STOPPED;
    PIE1bits.TMR1IE = 1;
    PIE3bits.RXB0IE = 1;
    PIE3bits.RXB1IE = 1;
    PIE3bits.ERRIE = 1;
}

/* ---- The answer timer ---- */

static void startAnswerTimer(void) {
    T1CON = T1CON_STOPPED;
    TMR1H = (byte)(ANSWER_START >> 8);
    TMR1L = (byte)ANSWER_START;
    PIR1bits.TMR1IF = 0;
    T1CON = T1CON_RUNNING;
}

static void stopAnswerTimer(void) {
    T1CON = T1CON_STOPPED;
    PIR1bits.TMR1IF = 0;
}

/* ---- Requests ---- */

/* All three buffers: the master queues one frame at a time, but a frame
 * that was on the bus when an earlier abort came may still be pending. */
static void abortPending(void) {
    CANCONbits.ABAT = 1;
    CANCONbits.ABAT = 0;
}

/* With every TX buffer still pending nothing goes out; the attempt then
 * times out like an unanswered one. */
static void sendAttempt(void) {
    request.data[ACT0_SEQ] = sequence++;
    tries++;
    myCANSendMessage(&request);
    startAnswerTimer();
}

void canSendMsg(byte scu, byte packet) {
    byte i;
    request.id = PROTO_ID(packet ? PROTO_KIND_ACT1 : PROTO_KIND_ACT0, scu);
    request.dlc = PROTO_DLC;
    for (i = 0; i < PAYLOAD; i++)
        request.data[i] = db[scu].act[packet][i];
    requestScu = scu;
    requestPacket = packet;
    tries = 0;
    waiting = true;
    sendAttempt();
}

bool canWaiting(void) { return waiting; }

bool canTimeout(void) {
    stopAnswerTimer();
    abortPending();
    if (tries < CAN_TRIES) {
        sendAttempt();
        return false;
    }
    waiting = false;
    alive &= (byte)~(1 << requestScu);
    return true;
}

/* An answer to an earlier attempt (its sequence number) is kept but does
 * not complete the request. */
static bool answersRequest(byte scu, byte buffer, byte seq) {
    return waiting && scu == requestScu && buffer == requestPacket && seq == request.data[ACT0_SEQ];
}

bool canReceiveMsg(byte buffer) {
    CANMessage msg;
    byte scu, i;
    /* A remote frame has no data field: the buffer's data bytes are not
     * its own. */
    bool remote = buffer ? RXB1CONbits.RXRTRRO : RXB0CONbits.RXRTRRO;
    bool got = buffer ? myCANReceiveMessage1(&msg) : myCANReceiveMessage0(&msg);
    if (!got || remote || msg.dlc != PROTO_DLC || PROTO_ID_KIND(msg.id) != PROTO_KIND_SENS0 + buffer)
        return false;
    scu = PROTO_ID_SCU(msg.id);
    for (i = 0; i < PROTO_DLC; i++)
        db[scu].sens[buffer][i] = msg.data[i];
    if (!answersRequest(scu, buffer, msg.data[SENS0_SEQ]))
        return false;
    stopAnswerTimer();
    waiting = false;
    alive |= (byte)(1 << scu);
    return true;
}

/* ---- The database ---- */

void canSetJoint(byte scu, byte param, const byte *values) {
    byte first = param == APPLY_POSITION ? ACT0_POS(0) : ACT0_TICKS(0);
    byte i;
    for (i = 0; i < PROTO_N_SERVOS; i++)
        db[scu].act[0][first + i] = values[i];
}

void canSetControlType(byte scu, byte type) {
    byte *flags = &db[scu].act[0][ACT0_FLAGS];
    *flags = (byte)((*flags & ~ACT0_CONTROL_MASK) | type);
}

void canSetParam(byte scu, byte param, const byte *values) {
    byte i;
    db[scu].act[1][ACT1_PARAM] = param;
    for (i = 0; i < PROTO_N_SERVOS; i++)
        db[scu].act[1][ACT1_VALUE(i)] = values[i];
}

const byte *canSensor(byte scu, byte packet) { return db[scu].sens[packet]; }

/* ---- Error state ---- */

void canLatchStatus(void) { comstatSeen |= COMSTAT; }

static byte errorState(byte comstat) {
    if (comstat & COMSTAT_TXBO)
        return CAN_STATE_BUSOFF;
    if (comstat & (COMSTAT_TXBP | COMSTAT_RXBP))
        return CAN_STATE_PASSIVE;
    return CAN_STATE_ACTIVE;
}

void canReadStatus(byte *reply) {
    canLatchStatus();
    reply[CANSTAT_STATE] = errorState(comstatSeen);
    reply[CANSTAT_TEC] = TXERRCNT;
    reply[CANSTAT_REC] = RXERRCNT;
    reply[CANSTAT_ALIVE] = alive;
    reply[CANSTAT_COMSTAT] = comstatSeen;
}

/* COMSTAT's error bits follow the counters and cannot be written; writing
 * 0 clears RXB0OVFL and RXB1OVFL.  Nothing is left to abort, even in
 * bus-off: every attempt is aborted when its time runs out, and the module
 * leaves bus-off by itself after 128 x 11 recessive bits. */
void canClearStatus(void) {
    COMSTAT = 0;
    comstatSeen = 0;
}
