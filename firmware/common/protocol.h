/* The slave units' CAN protocol: identifiers and payloads of the actuation
 * packets (master -> SCU) and sensor packets (SCU -> master).  One
 * definition for the firmware (PIC18 C) and the host code (C++): plain C,
 * unsigned char bytes, no types from either side.  docs/protocol.md is the
 * reading of it. */
#ifndef PHUA_PROTOCOL_H
#define PHUA_PROTOCOL_H

#define PROTO_N_SCU 8
#define PROTO_N_SERVOS 3
#define PROTO_N_SPECIAL 4
#define PROTO_DLC 8

/* 11-bit standard identifiers: 0x100 | kind << 3 | scu.  A lower identifier
 * wins arbitration, so the master's actuation packets go before the sensor
 * packets.  Each SCU's acceptance filters match one identifier exactly. */
#define PROTO_ID_BASE 0x100
#define PROTO_KIND_ACT0 0  /* motion: references, durations, control type */
#define PROTO_KIND_ACT1 1  /* controller parameters */
#define PROTO_KIND_SENS0 2 /* answer to ACT0: state, positions, currents */
#define PROTO_KIND_SENS1 3 /* answer to ACT1: velocities, special sensors */
#define PROTO_ID(kind, scu) (PROTO_ID_BASE | ((kind) << 3) | ((scu) & 7))
#define PROTO_ID_KIND(id) (((id) >> 3) & 3)
#define PROTO_ID_SCU(id) ((id) & 7)
#define PROTO_ID_VALID(id) (((id) & 0x7E0) == PROTO_ID_BASE)
#define PROTO_ID_MASK 0x7FF

/* Control types (field PARAM_CONTROLON). */
#define NO_CONTROL 0         /* open loop */
#define LOCOMOTION_CONTROL 1 /* incremental PID on each servo's position */
#define REACTION_CONTROL 2   /* foot reaction forces */
#define BALANCE_CONTROL 3    /* Jacobian, trunk balance */

/* Actuation packet 0, byte 0. */
#define ACT0_CONTROL_MASK 0x03 /* PARAM_CONTROLON */
#define ACT0_PWM_ON 0x04
#define ACT0_FILTER_ON 0x08
#define ACT0_REINIT 0x10       /* back to the home positions */
/* Bytes 1..3 positions (signed degrees), 4..6 durations (ticks of 20 ms,
 * 0 = free traject), 7 sequence number. */
#define ACT0_FLAGS 0
#define ACT0_POS(i) (1 + (i))
#define ACT0_TICKS(i) (4 + (i))
#define ACT0_SEQ 7

/* Actuation packet 1: byte 0 the parameter, bytes 1..3 its value for each
 * servo, 7 sequence number.  Gains are unsigned, in 1/16 (PARAM_GAIN_SHIFT). */
#define ACT1_PARAM 0
#define ACT1_VALUE(i) (1 + (i))
#define ACT1_SEQ 7
#define PARAM_KP 0
#define PARAM_KI 1
#define PARAM_KD 2
#define PARAM_PIDON 3 /* value: 0 off, 1 on */
/* Sets nothing: a request for sensor packet 1 (the master's readings of
 * velocities and special sensors); values 0. */
#define PARAM_POLL 0xFF
#define PARAM_GAIN_SHIFT 4

/* Sensor packet 0: byte 0 state, 1..3 positions (signed degrees), 4..6
 * currents (0..100), 7 the sequence number of the packet answered. */
#define SENS0_STATE 0
#define SENS0_POS(i) (1 + (i))
#define SENS0_CURRENT(i) (4 + (i))
#define SENS0_SEQ 7
#define STATE_PWM 0x01
#define STATE_FILTER 0x02
#define STATE_DEADLINE_ERROR 0x04
#define STATE_MOTION_FIN(i) (0x08 << (i))
#define STATE_CALIBRATED 0x40
#define STATE_CAN_ERROR 0x80 /* checkCan: error-passive or bus-off seen */

/* Sensor packet 1: bytes 0..2 velocities (signed, units of
 * PROTO_VEL_UNIT_DEG_S), 3..6 the special sensors (force sensors FL, FR,
 * RL, RR: 0..255, 128 = the calibrated zero), 7 the sequence number. */
#define SENS1_VEL(i) (i)
#define SENS1_SPECIAL(i) (3 + (i))
#define SENS1_SEQ 7
#define PROTO_VEL_UNIT_DEG_S 5

#endif
