/* USART (master): the serial link to the PC, 6-byte frames both ways
 * (firmware/common/serial_protocol.h, docs/protocol.md).  The drivers of
 * the manual's Tabela 2 keep three buffers: RX (the command being
 * received), external (the command being served) and TX (the last reply,
 * kept for MESSAGE_ERROR); Tabela 3's functions build the replies. */
#ifndef PHUA_MASTER_USART_H
#define PHUA_MASTER_USART_H

#include "TYPES.h"

/* 113 636 Bd 8N1 (SPBRG 21, BRGH 1), the RX interrupt, buffers empty, and
 * Timer0, the inter-byte timer, stopped. */
void usartInit(void);
/* True while the RX buffer holds bytes: a command is coming in. */
bool usartStreamMode(void);
/* A received byte into the RX buffer (dropped when it is full); returns
 * how many bytes it holds. */
byte usartStoreRx(byte b);
/* The next byte of the reply; after the last one the TX interrupt is off. */
byte usartGetTx(void);
/* True while a reply has bytes left to send. */
bool usartSending(void);
/* Zero a buffer and its count. */
void usartResetRxBuff(void);
void usartResetTxBuff(void);
/* A byte into the external buffer, which holds the command being served. */
void usartStore2extBuff(byte b);
/* The RX buffer's command into the external buffer; the RX buffer is then
 * free for the next command. */
void usartTakeFrame(void);
/* (Re)start Timer0 for RX_GAP_MS, or stop it. */
void usartGapStart(void);
void usartGapStop(void);

/* Replies (Tabela 3): the test message; the command in the external
 * buffer with byte 0 replaced by `status` (MESSAGE_*). */
void usartSendTestMsg(void);
void usartSendStatus(byte status);
/* Serve the command in the external buffer: a reply at once, or a CAN
 * request whose answer usartSendAnswer turns into the reply. */
void usartProcessMsg(void);
/* The SCU answered the command's CAN request with sensor packet `packet`. */
void usartSendAnswer(byte packet);

#endif
