/* CANdrivers: the CAN module's buffers through their register blocks.  A TX
 * or RX buffer is 14 consecutive registers (CON, SIDH, SIDL, EIDH, EIDL,
 * DLC, D0..D7), so one routine serves all of them through a pointer to CON,
 * as Microchip's own CAN library does. */
#include <xc.h>

#include "CANdrivers.h"

#define CAN_MODE_MASK 0xE0
#define CAN_MODE_NORMAL 0x00
#define CAN_MODE_CONFIG 0x80

#define BUF_SIDH 1
#define BUF_SIDL 2
#define BUF_DLC 5
#define BUF_DATA 6

#define TXREQ_BIT 0x08
#define RXFUL_BIT 0x80
#define DLC_MASK 0x0F
#define MAX_DLC 8
#define RXM_STANDARD 0x20 /* RXBnCON RXM = 01: valid standard frames only */

static void requestMode(byte mode) {
    CANCON = mode;
    while ((CANSTAT & CAN_MODE_MASK) != mode)
        ;
}

/* An 11-bit identifier in a SIDH/SIDL pair: SID10..3, then SID2..0 in bits
 * 7..5; EXIDE/EXIDEN (bit 3) 0 for standard frames. */
static void writeStdId(volatile byte *sidh, word id) {
    sidh[0] = (byte)(id >> 3);
    sidh[1] = (byte)((id & 7) << 5);
}

static word readStdId(const volatile byte *sidh) {
    return (word)(((word)sidh[0] << 3) | (sidh[1] >> 5));
}

void myCANInitialize(const CANConfig *config) {
    requestMode(CAN_MODE_CONFIG);                          /* 1 */
    BRGCON2 = config->brgcon2;                             /* 2 segments */
    BRGCON3 = config->brgcon3;
    BRGCON1 = config->brgcon1;                             /* 3 bit rate */
    writeStdId(&RXM0SIDH, config->mask[0]);                /* 4 masks */
    writeStdId(&RXM1SIDH, config->mask[1]);
    writeStdId(&RXF0SIDH, config->filter[0]);              /* 5 filters */
    writeStdId(&RXF1SIDH, config->filter[1]);
    writeStdId(&RXF2SIDH, config->filter[2]);
    writeStdId(&RXF3SIDH, config->filter[3]);
    writeStdId(&RXF4SIDH, config->filter[4]);
    writeStdId(&RXF5SIDH, config->filter[5]);
    TXB0SIDL = 0;                                          /* 6 standard ids */
    TXB1SIDL = 0;
    TXB2SIDL = 0;
    TXB0CON = 0x03;                                        /* 7 TXPRI 3, 2, 1 */
    TXB1CON = 0x02;
    TXB2CON = 0x01;
    RXB0CON = RXM_STANDARD;                                /* 8, 9: no RXB0DBEN */
    RXB1CON = RXM_STANDARD;
    PIR3bits.RXB0IF = 0;                                   /* 10 */
    PIR3bits.RXB1IF = 0;
    RXB0CONbits.RXFUL = 0;                                 /* 11 */
    RXB1CONbits.RXFUL = 0;
    requestMode(CAN_MODE_NORMAL);                          /* 12 */
}

static bool sendFrom(volatile byte *con, const CANMessage *msg) {
    byte i;
    byte n = msg->dlc > MAX_DLC ? MAX_DLC : msg->dlc;
    if (*con & TXREQ_BIT)
        return false;
    writeStdId(con + BUF_SIDH, msg->id);
    con[BUF_DLC] = n;
    for (i = 0; i < n; i++)
        con[BUF_DATA + i] = msg->data[i];
    *con |= TXREQ_BIT;
    return true;
}

bool myCANSendMessage0(const CANMessage *msg) { return sendFrom(&TXB0CON, msg); }
bool myCANSendMessage1(const CANMessage *msg) { return sendFrom(&TXB1CON, msg); }
bool myCANSendMessage2(const CANMessage *msg) { return sendFrom(&TXB2CON, msg); }

bool myCANSendMessage(const CANMessage *msg) {
    return myCANSendMessage0(msg) || myCANSendMessage1(msg) || myCANSendMessage2(msg);
}

static bool receiveFrom(volatile byte *con, CANMessage *msg) {
    byte i;
    if (!(*con & RXFUL_BIT))
        return false;
    msg->id = readStdId(con + BUF_SIDH);
    msg->dlc = con[BUF_DLC] & DLC_MASK;
    if (msg->dlc > MAX_DLC)
        msg->dlc = MAX_DLC;
    for (i = 0; i < msg->dlc; i++)
        msg->data[i] = con[BUF_DATA + i];
    *con &= (byte)~RXFUL_BIT;
    return true;
}

/* RXB0 is reached at 0xF60, where the window shows it while WIN = 000. */
bool myCANReceiveMessage0(CANMessage *msg) { return receiveFrom(&RXB0CON, msg); }
bool myCANReceiveMessage1(CANMessage *msg) { return receiveFrom(&RXB1CON, msg); }

bool myCANReceiveMessage(CANMessage *msg) {
    return myCANReceiveMessage0(msg) || myCANReceiveMessage1(msg);
}
