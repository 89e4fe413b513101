#include "tiny.h"

void main(void) {
    LATB = 1;
    Nop();
}
