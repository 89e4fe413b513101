#include "tiny.h"

void __attribute__((annotate("pic18.interrupt.high_priority"), used)) high(void) { LATB = 1; }

void main(void) {}
