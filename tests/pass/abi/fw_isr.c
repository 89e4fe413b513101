/* The interrupt half of the ABI test firmware: this file's strong
 * __pic18_pass_info (both ISRs) wins over fw_main.c's weak one. */
#include <xc.h>

void __interrupt(high_priority) on_high(void) {
    LATCbits.LATC0 = 1; /* BSF: 1, after the 5-Tcy prologue; epilogue 6 */
}

void __interrupt(low_priority) on_low(void) {
    LATCbits.LATC1 = 0; /* BCF */
}
