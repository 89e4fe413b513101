/* CAN (slave): the unit's exchange with the master over CAN.  Actuation
 * packets 0 and 1 arrive in RXB0 and RXB1 (each buffer's filters take only
 * this unit's identifier of one kind), sensor packets 0 and 1 answer them
 * (firmware/common/protocol.h, docs/protocol.md).  The interrupts are on the
 * low priority: PIC2's lowISR calls receiveCanMessage and sendCanMessage. */
#ifndef PHUA_CAN_H
#define PHUA_CAN_H

#include "TYPES.h"

/* The unit's address from the jumpers on RA1..RA3 (ADCON1's PCFG must make
 * them digital first: PIC2's initPic does). */
byte scuAddress(void);
/* CAN module at 1 Mbit/s, filters for this unit, RXB0/RXB1 interrupts on
 * the low priority. */
void initCan(void);
/* Actuation packet `packet` (0 or 1) from its RX buffer into the actuators'
 * database; false if the buffer held none. */
bool receiveCanMessage(byte packet);
/* Sensor packet `packet` (0 or 1) from the sensors' database. */
void sendCanMessage(byte packet);
/* COMSTAT's error-passive and bus-off bits into sensors.sysStatus.canError
 * (set while any is seen, cleared once a sensor packet 0 carried it and the
 * module is error-active); in bus-off the pending TX buffers are aborted
 * and the module recovers by itself after 128 x 11 recessive bits (F16). */
void checkCan(void);

#endif
