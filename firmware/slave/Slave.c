/* Slave: the SCU's main program (manual Fig. 6).  Start-up, calibration,
 * then one pass of trajectories and controllers per PWM period; RB0 is high
 * while that work runs, so a scope (or a test) sees the load per period. */
#include <xc.h>

#include "CAN.h"
#include "GLOBAL.h"
#include "PIC2.h"
#include "SERVO.h"
#include "TRAJECTORY.h"

void main(void) {
    initGlobal();
    initPic();
    initCan();
    calibration();
    initTrajectory();
    initController();
    for (;;) {
        waitTick();
        LATBbits.LATB0 = 1;
        trajectory();
        controller();
#if defined(CONTROL_EXTRA_US)
        /* Stands for more user code: the overload configuration (F11). */
        delay(CONTROL_EXTRA_US);
#endif
#if defined(BALANCE_EXTRA_US)
        /* Stands for a heavier balance controller: the overload comes and
         * goes with the master's choice of controller (F20). */
        if (actuators.controlType == BALANCE_CONTROL)
            delay(BALANCE_EXTRA_US);
#endif
        checkCan();
        LATBbits.LATB0 = 0;
    }
}
