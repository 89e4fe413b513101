/* CANdrivers: device drivers of the PIC18F258's CAN module, shared by the
 * master and the slave units.  Standard (11-bit) identifiers only. */
#ifndef PHUA_CANDRIVERS_H
#define PHUA_CANDRIVERS_H

#include "TYPES.h"

/* 1 Mbit/s: TQ = 2 (BRP + 1) / Fosc = 100 ns, so BRP = Fosc / 20 MHz - 1
 * (1 at 40 MHz, 0 at 20 MHz); 10 TQ a bit = sync 1 + PRSEG 3 + SEG1PH 3 +
 * SEG2PH 3 (sample point at 70 %), SJW 1 TQ (BRGCON1 bits 7..6 = 00). */
#define CAN_TQ_HZ 10000000UL
#define CAN_BRGCON1_1MBIT_AT(fosc) ((byte)((fosc) / (2UL * CAN_TQ_HZ) - 1))
#define CAN_BRGCON1_1MBIT CAN_BRGCON1_1MBIT_AT(40000000UL) /* the master's 40 MHz: BRP 1 */
#define CAN_BRGCON2_1MBIT 0x92 /* SEG2PHTS, one sample, SEG1PH 3 TQ, PRSEG 3 TQ */
#define CAN_BRGCON3_1MBIT 0x02 /* SEG2PH 3 TQ */

#define CAN_STD_ID_MASK 0x7FF

typedef struct {
    byte brgcon1, brgcon2, brgcon3;
    word mask[2];   /* RXM0 (RXB0), RXM1 (RXB1): 1 = the identifier bit counts */
    word filter[6]; /* RXF0, RXF1 (RXB0); RXF2..RXF5 (RXB1) */
} CANConfig;

typedef struct {
    word id;      /* 11-bit standard identifier */
    byte dlc;     /* 0..8 */
    byte data[8];
} CANMessage;

/* The manual's 12-step sequence: configuration mode, bit timing, masks,
 * filters, standard identifiers, TX priorities, RX modes, then normal mode. */
void myCANInitialize(const CANConfig *config);

/* Queue a frame in the first empty TX buffer (TXB0 first); false if all
 * three are still pending. */
bool myCANSendMessage(const CANMessage *msg);
bool myCANSendMessage0(const CANMessage *msg);
bool myCANSendMessage1(const CANMessage *msg);
bool myCANSendMessage2(const CANMessage *msg);

/* Take the frame of the first full RX buffer (RXB0 first) and release the
 * buffer; false if both are empty. */
bool myCANReceiveMessage(CANMessage *msg);
bool myCANReceiveMessage0(CANMessage *msg);
bool myCANReceiveMessage1(CANMessage *msg);

#endif
