/* The calibration suite's harness: a kernel is the code of main between
 * BEGIN() and END(), bracketed by writes to RB0 (BSF LATB,0 / BCF LATB,0).
 * Both simulators time the two writes; the interval is the kernel's cycles
 * plus the BCF's one.  The same source builds for the host (pic18-cc
 * --profile sdcc) and for the real part (pic18-cc --hex). */
#ifndef COST_KERNEL_H
#define COST_KERNEL_H

#include <stdint.h>
#include <xc.h>

/* SDCC never inlines a function not declared inline; clang must not either,
 * or a call kernel would measure no call. */
#ifdef __SDCC
#define NOINLINE
#else
#define NOINLINE __attribute__((noinline))
#endif

#define BEGIN()                    \
    do {                           \
        TRISBbits.TRISB0 = 0;      \
        LATBbits.LATB0 = 1;        \
    } while (0)
#define END()                      \
    do {                           \
        LATBbits.LATB0 = 0;        \
        for (;;)                   \
            ;                      \
    } while (0)

#endif
