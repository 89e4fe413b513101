/* CAN (master): the exchange with the slave units (firmware/common/
 * protocol.h, docs/protocol.md) and the per-SCU database: what the master
 * last asked each unit for and the last sensor packets each answered.  At
 * most one request is outstanding; it is answered, or sent again after
 * CAN_ANSWER_MS (Timer1) up to CAN_TRIES times. */
#ifndef PHUA_MASTER_CAN_H
#define PHUA_MASTER_CAN_H

#include "TYPES.h"

/* The CAN module at 1 Mbit/s taking every unit's sensor packets (0 into
 * RXB0, 1 into RXB1), the database at its start-up values, Timer1 (the
 * answer timer) stopped; RXB0, RXB1, error and Timer1 interrupts on. */
void canInit(void);
/* Actuation packet `packet` (0 or 1) for `scu` from the database, with the
 * next sequence number, and the answer timer started. */
void canSendMsg(byte scu, byte packet);
/* The sensor packet in RX buffer `buffer` (0 or 1) into the database;
 * true when it answers the outstanding request. */
bool canReceiveMsg(byte buffer);
/* Forget the errors seen (the manual: reset the CAN bus error state):
 * the error bits latched since the last call and COMSTAT's overflow bits. */
void canClearStatus(void);

/* A request is outstanding. */
bool canWaiting(void);
/* Timer1 ran out: the attempt is aborted and sent again, or after the last
 * attempt given up (true; the unit's alive bit is cleared). */
bool canTimeout(void);
/* COMSTAT's bits into the error state latched until canClearStatus. */
void canLatchStatus(void);
/* READCANSTAT's bytes 1..5 (serial_protocol.h CANSTAT_*) into reply. */
void canReadStatus(byte *reply);

/* The database: APPLY_POSITION (signed degrees) or APPLY_DURATION (ticks)
 * of the three servos for the next actuation packets 0; the unit's control
 * type (PARAM_CONTROLON); a parameter and its three values for the next
 * actuation packet 1. */
void canSetJoint(byte scu, byte param, const byte *values);
void canSetControlType(byte scu, byte type);
void canSetParam(byte scu, byte param, const byte *values);
/* The last sensor packet `packet` (0 or 1) from `scu`, its 8 bytes (zeros
 * before the first). */
const byte *canSensor(byte scu, byte packet);

#endif
