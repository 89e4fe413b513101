/* K8 (reference section 4): a call with three 2-byte arguments
 * (LucasCyka/pic18fXC8 lcd_write, XC8 2.45 Free): 4 x (MOVLW, MOVWF) + 6 for
 * the pointer + CALL, about 16 Tcy at the caller.  The callee here keeps one
 * argument (MOVLB, MOVFF: 3) and returns (RETURN 2): 16 + 5.
 * published: xc8-free 21 */
#include "kernel.h"

volatile uint8_t last_col;

NOINLINE void lcd_write(uint16_t row, uint16_t col, const char *text)
{
    (void)row;
    (void)text;
    last_col = (uint8_t)col;
}

void main(void)
{
    BEGIN();
    lcd_write(1, 2, "hi");
    END();
}
