/* Master: the master's main program.  After initPic it stays in the
 * manual's "dummy task": everything the master does happens in PIC's isr,
 * driven by the USART and CAN interrupts (docs/master-firmware.md). */
#include <xc.h>

#include "PIC.h"

/* Configuration words, as the slave's (Slave.c): a 10 MHz crystal through
 * the 4x PLL (Fosc 40 MHz, _XTAL_FREQ), no watchdog, no low-voltage
 * programming.  The host build ignores the pragma. */
#pragma config OSC = HSPLL, WDT = OFF, LVP = OFF

void main(void) {
    initPic();
    for (;;)
        ;
}
