/* The XC8 idioms PIC18 firmware uses, for SDCC's PIC16 port building for the
 * real PIC18F258 (pic18-cc --hex).  The host build's xc.h is generated with
 * the register header; this one only maps idioms onto SDCC's own.
 *
 * __interrupt(high_priority) and __interrupt(low_priority) are not here:
 * SDCC wants the attribute after the declarator, so pic18-cc --hex rewrites
 * "void __interrupt(P) NAME(void)" to "void NAME(void) __interrupt(N)"
 * (N = 1 for the high vector 0x0008, 2 for the low one 0x0018) before
 * compiling. */
#ifndef PIC18_SDCC_XC_H
#define PIC18_SDCC_XC_H

#include <pic18fregs.h> /* the generated pic18f258.h; Nop(), ClrWdt() */
#include <delay.h>

#define NOP() Nop()
#define CLRWDT() ClrWdt()

/* XC8's placement by section means nothing to SDCC; __at is SDCC's own. */
#define __section(name)

#define __bit _Bool

/* XC8's _delay(n) waits exactly n Tcy.  SDCC has only the 10/100/1000-Tcy
 * loops of delay.h, so this waits n Tcy to within 10 Tcy plus the calls
 * (about 10 Tcy each); n must be a constant below 256 000.  Conditional
 * expressions, not if statements: SDCC folds them just the same, but warns
 * "unreachable code" for each if whose constant condition is false. */
#define _delay(n)                                                               \
    do {                                                                        \
        ((n) >= 1000UL ? delay1ktcy((unsigned char)((n) / 1000UL)) : (void)0);  \
        ((n) % 1000UL >= 100UL                                                  \
             ? delay100tcy((unsigned char)(((n) % 1000UL) / 100UL))             \
             : (void)0);                                                        \
        ((n) % 100UL >= 10UL                                                    \
             ? delay10tcy((unsigned char)(((n) % 100UL) / 10UL))                \
             : (void)0);                                                        \
    } while (0)
#define __delay_us(x) _delay((unsigned long)((x) * (_XTAL_FREQ / 4000000.0)))
#define __delay_ms(x) _delay((unsigned long)((x) * (_XTAL_FREQ / 4000.0)))

#define ei() (INTCONbits.GIE = 1)
#define di() (INTCONbits.GIE = 0)

#endif /* PIC18_SDCC_XC_H */
