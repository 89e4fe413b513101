/* PIC (master): start-up and the interrupt routine, the manual's Figs. 2
 * and 4 (lost in its text; docs/master-firmware.md gives the algorithm).
 *
 * A command is complete after 6 bytes, or cut short when RX_GAP_MS pass
 * without its next byte.  It is served at once unless the master is busy
 * (a CAN request outstanding or a reply going out); then it waits in the
 * RX buffer until the reply has gone.  A command with a reception error
 * (FERR, OERR, cut short, bytes past its end while it waited) is answered
 * with MESSAGE_RXERROR. */
#include <xc.h>

#include "CAN.h"
#include "PIC.h"
#include "USART.h"
#include "serial_protocol.h"

#define RCSTA_OERR 0x02
#define RCSTA_FERR 0x04

static bool frameReady; /* a complete command waits in the RX buffer */
static bool frameBad;   /* the command in the RX buffer had a reception error */

void initPic(void) {
    usartInit();
    canInit();
    INTCONbits.PEIE = 1;
    INTCONbits.GIE = 1;
}

static bool busy(void) { return canWaiting() || usartSending(); }

static void serveFrame(void) {
    bool bad = frameBad;
    frameReady = false;
    frameBad = false;
    usartTakeFrame();
    if (bad)
        usartSendStatus(MESSAGE_RXERROR);
    else
        usartProcessMsg();
}

static void frameEnded(void) {
    frameReady = true;
    if (!busy())
        serveFrame();
}

/* FERR and OERR describe the word at the top of the FIFO: RCSTA is read
 * before RCREG.  After an overrun the receiver restarts only when CREN is
 * cleared and set again. */
static void receiveByte(void) {
    byte status = RCSTA;
    byte b = RCREG;
    if (status & (RCSTA_FERR | RCSTA_OERR))
        frameBad = true;
    if (status & RCSTA_OERR) {
        RCSTAbits.CREN = 0;
        RCSTAbits.CREN = 1;
    }
    if (frameReady) {
        frameBad = true; /* past the end of the command that waits */
        return;
    }
    usartGapStart();
    if (usartStoreRx(b) == SERIAL_FRAME_BYTES)
        frameEnded();
}

/* Timer0 runs out RX_GAP_MS after the last byte received: a command still
 * coming in then (bytes in the RX buffer, not a complete one waiting) was
 * cut short; after a complete one the buffer is empty or waiting. */
static void gapTimeout(void) {
    usartGapStop();
    if (usartStreamMode() && !frameReady) {
        frameBad = true;
        frameEnded();
    }
}

static void canAnswer(byte buffer) {
    if (canReceiveMsg(buffer))
        usartSendAnswer(buffer);
}

static void answerTimeout(void) {
    if (canTimeout())
        usartSendStatus(MESSAGE_CANERROR);
}

/* Once the last byte is in TXREG the master is free for a waiting command. */
static void transmit(void) {
    TXREG = usartGetTx();
    if (frameReady && !busy())
        serveFrame();
}

/* The RX FIFO holds two bytes, 880 Tcy apart at 113 636 Bd: served first.
 * A CAN answer before its timer, so an answer and its timeout falling
 * together complete the request. */
void __interrupt() isr(void) {
    while (PIR1bits.RCIF)
        receiveByte();
    if (PIR3bits.RXB0IF) {
        PIR3bits.RXB0IF = 0;
        canAnswer(0);
    }
    if (PIR3bits.RXB1IF) {
        PIR3bits.RXB1IF = 0;
        canAnswer(1);
    }
    if (PIR3bits.ERRIF) {
        PIR3bits.ERRIF = 0;
        canLatchStatus();
    }
    if (PIR1bits.TMR1IF)
        answerTimeout();
    if (INTCONbits.TMR0IF)
        gapTimeout();
    if (PIE1bits.TXIE && PIR1bits.TXIF)
        transmit();
#if defined(ISR_EXTRA_TCY)
    /* Stands for a slower interrupt routine: the overrun test's variant. */
    _delay(ISR_EXTRA_TCY);
#endif
}
