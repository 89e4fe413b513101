/* The serial protocol between the PC and the master (RS-232): codes, frame
 * layouts and timing.  One definition for the master firmware (PIC18 C),
 * the simulator's tools and tests (C++) and the PC toolbox, which parses
 * this file: every value is a plain "#define NAME value" line, a number
 * with no expression, so keep it so.  docs/protocol.md (The serial link)
 * is the reading of it. */
#ifndef PHUA_SERIAL_PROTOCOL_H
#define PHUA_SERIAL_PROTOCOL_H

/* ---- The line: 8N1, no flow control ---- */
/* SPBRG 21 with BRGH 1 at Fosc 40 MHz: Fosc / (16 x 22) = 113636 Bd,
 * -1.36 % from the 115200 Bd a host port is set to, within what a UART's
 * 16x sampling tolerates. */
#define SERIAL_SPBRG 21
#define SERIAL_BRGH 1
#define SERIAL_BAUD 113636
#define SERIAL_HOST_BAUD 115200
/* A byte is 10 bits: 88 Tcy each at 40 MHz, 880 Tcy (88 us) a byte. */
#define SERIAL_BIT_TCY 88

/* ---- Frames: every message, both ways, is 6 bytes ---- */
#define SERIAL_FRAME_BYTES 6
/* PC -> master: [code, scu, param, d1, d2, d3]. */
#define MSG_CODE 0
#define MSG_SCU 1
#define MSG_PARAM 2
#define MSG_D1 3
#define MSG_D2 4
#define MSG_D3 5

/* ---- Command codes (PC -> master); command codes stay below 0x80 ---- */
#define CMD_TEST 0x01        /* calibcom: reply TEST_MSG_0..5 */
#define CMD_READCANSTAT 0x02 /* readcanstat: reply [0x02, CANSTAT_* bytes] */
#define CMD_READJOINT 0x03   /* readjoint: reply [0x03, param << 4 | scu, state, v1, v2, v3] */
#define CMD_READSPECIAL 0x04 /* readspecial: reply [0x04, scu, s1, s2, s3, s4] */
#define CMD_APPLYJOINT 0x05  /* applyjoint: reply the command, byte 0 the status */
#define CMD_APPLYCONTROL 0x06 /* applycontrol: reply the command, byte 0 the status */
#define MESSAGE_ERROR 0xFD   /* PC -> master: send your last reply again, byte for byte */

/* ---- Status codes (master -> PC), in byte 0 of a reply that is otherwise
 * the command's bytes 1..5 as the master received them ---- */
#define MESSAGE_SUCESS 0xFB    /* the manual's spelling: the actuation was applied */
#define MESSAGE_INVREQ 0xFC    /* invalid parameters: nothing was sent to the SCU */
#define MESSAGE_RXERROR 0xFE   /* the command was not received properly: send it again */
#define MESSAGE_CANERROR 0xFF  /* the SCU did not answer (CAN_TRIES attempts) */

/* ---- The test message (usartSendTestMsg) ---- */
#define TEST_MSG_0 0xFA
#define TEST_MSG_1 0xF9
#define TEST_MSG_2 0xF8
#define TEST_MSG_3 0xF7
#define TEST_MSG_4 0xF6
#define TEST_MSG_5 0xF5

/* ---- Parameters ---- */
#define SERIAL_SCU_COUNT 8   /* scu 0..7 */
/* READJOINT */
#define JOINT_POSITION 0     /* signed degrees */
#define JOINT_VELOCITY 1     /* signed, units of 5 deg/s (PROTO_VEL_UNIT_DEG_S) */
#define JOINT_CURRENT 2      /* 0..100 */
#define READJOINT_PARAM_SHIFT 4 /* reply byte 1: param << 4 | scu */
/* APPLYJOINT: d1..d3 the three servos' values */
#define APPLY_POSITION 0     /* signed degrees, -90..90 */
#define APPLY_DURATION 1     /* trajectory ticks of 20 ms, 0 = at once */
#define APPLY_POSITION_MIN -90
#define APPLY_POSITION_MAX 90
/* APPLYCONTROL: the manual's order 0 KI, 1 KP, 2 KD, 3 "PID on"; gains
 * unsigned in 1/16; CONTROL_ON takes 0..3 per servo: 0 the servo's
 * controller off, else the unit's control type (NO_CONTROL excluded,
 * LOCOMOTION_CONTROL 1, REACTION_CONTROL 2, BALANCE_CONTROL 3), the same
 * for every servo switched on. */
#define CONTROL_KI 0
#define CONTROL_KP 1
#define CONTROL_KD 2
#define CONTROL_ON 3
#define CONTROL_ON_MAX 3

/* ---- READCANSTAT reply bytes ---- */
#define CANSTAT_STATE 1      /* CAN_STATE_*: the worst since the last READCANSTAT */
#define CANSTAT_TEC 2        /* TXERRCNT now */
#define CANSTAT_REC 3        /* RXERRCNT now */
#define CANSTAT_ALIVE 4      /* bit n: SCU n answered the last request sent to it */
#define CANSTAT_COMSTAT 5    /* every COMSTAT bit seen since the last READCANSTAT */
#define CAN_STATE_ACTIVE 0
#define CAN_STATE_PASSIVE 1
#define CAN_STATE_BUSOFF 2

/* ---- Timing ---- */
/* A command whose next byte does not come within RX_GAP_MS is cut short:
 * it is answered with MESSAGE_RXERROR. */
#define RX_GAP_MS 50
/* A CAN request is sent CAN_TRIES times, each waiting CAN_ANSWER_MS for
 * the SCU's answer, before MESSAGE_CANERROR. */
#define CAN_ANSWER_MS 2
#define CAN_TRIES 3
/* The PC's side: a reply not in within PC_READ_MS is asked for again with
 * MESSAGE_ERROR; a command is given up after PC_MAX_TRIES attempts. */
#define PC_READ_MS 100
#define PC_MAX_TRIES 5

#endif
