/* A slave's CAN side reduced to an echo: accepts the actuation packets 0
 * and 1 addressed to the SCU id on its jumpers (RA1..RA3) and answers each
 * with the sensor packet of the same number (ACT0 -> SENS0, ACT1 -> SENS1)
 * carrying the received eight bytes unchanged. */
#include "can_node.h"

#include "protocol.h"
#include "slave_pins.h"

static unsigned char scu;

static void accept_actuation(void) {
    unsigned int id = PROTO_ID(PROTO_KIND_ACT0, scu);
    unsigned int mask = PROTO_ID_MASK & ~(1u << 3); /* kinds 0 and 1 */
    RXF0SIDH = (unsigned char)(id >> 3);
    RXF0SIDL = (unsigned char)((id & 7) << 5);
    RXM0SIDH = (unsigned char)(mask >> 3);
    RXM0SIDL = (unsigned char)((mask & 7) << 5);
    RXF1SIDH = RXF0SIDH;
    RXF1SIDL = RXF0SIDL;
    RXB0CON = 0x00;
}

static void answer(void) {
    unsigned char kind = (unsigned char)(((RXB0SIDH << 3) | (RXB0SIDL >> 5)) >> 3) & 3;
    unsigned int id = PROTO_ID(kind + PROTO_KIND_SENS0, scu);
    while (TXB0CONbits.TXREQ)
        ;
    TXB0SIDH = (unsigned char)(id >> 3);
    TXB0SIDL = (unsigned char)((id & 7) << 5);
    TXB0DLC = PROTO_DLC;
    TXB0D0 = RXB0D0;
    TXB0D1 = RXB0D1;
    TXB0D2 = RXB0D2;
    TXB0D3 = RXB0D3;
    TXB0D4 = RXB0D4;
    TXB0D5 = RXB0D5;
    TXB0D6 = RXB0D6;
    TXB0D7 = RXB0D7;
    TXB0CONbits.TXREQ = 1;
}

void main(void) {
    TRISA = 0xFF;
    ADCON1 = 0x0E; /* PCFG 1110: RA1..RA3 digital */
    scu = (PORTA & PIN_SCU_ID_MASK) >> PIN_SCU_ID_SHIFT;
    can_mode(CAN_MODE_CONFIG);
    can_bit_timing();
    accept_actuation();
    can_mode(CAN_MODE_NORMAL);
    while (1) {
        while (!PIR3bits.RXB0IF)
            ;
        answer();
        RXB0CONbits.RXFUL = 0;
        PIR3bits.RXB0IF = 0;
    }
}
