#include "tiny.h"

void __attribute__((annotate("pic18.interrupt.low_priority"), used)) low(void) { LATB = 2; }
