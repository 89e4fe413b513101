/* PIC (master): the PIC's start-up and its one interrupt routine, which
 * runs the serial link to the PC and the CAN link to the slave units. */
#ifndef PHUA_MASTER_PIC_H
#define PHUA_MASTER_PIC_H

/* 10 MHz crystal, HS-PLL: the slaves' clock (docs/slave-firmware.md F1). */
#define _XTAL_FREQ 40000000UL
#define TCY_PER_MS (_XTAL_FREQ / 4 / 1000)

/* The USART and the CAN module with their timers; interrupts on, in
 * compatibility mode (one vector, IPEN = 0). */
void initPic(void);

#endif
