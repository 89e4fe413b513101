/* The firmware's view of the generated headers: every register name, bit
 * field and 16-bit name must land on the right byte and bits of __pic18_sfr.
 * Plain C, as firmware is.  Each bits type being one byte is checked by the
 * header's own _Static_asserts, so compiling this file checks all of them. */
#define _XTAL_FREQ 40000000UL
#include <xc.h>

#include <stdio.h>

volatile unsigned char __pic18_sfr[4096];

static int failures;

#define CHECK(cond)                                                                                                    \
    do {                                                                                                               \
        if (!(cond)) {                                                                                                 \
            fprintf(stderr, "%s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #cond);                                   \
            ++failures;                                                                                                \
        }                                                                                                              \
    } while (0)

static void fill(unsigned char v) {
    for (unsigned i = 0; i < sizeof __pic18_sfr; ++i)
        __pic18_sfr[i] = v;
}

static void test_single_bits(void) {
    fill(0);
    INTCONbits.TMR0IF = 1;
    CHECK(__pic18_sfr[0xFF2] == 0x04);
    PIR3bits.RXB0IF = 1;
    CHECK(__pic18_sfr[0xFA4] == 0x01);
    LATCbits.LATC0 = 1;
    CHECK(__pic18_sfr[0xF8B] == 0x01);
    fill(0xFF);
    INTCONbits.TMR0IF = 0;
    CHECK(__pic18_sfr[0xFF2] == 0xFB);
}

static void test_multibit_fields(void) {
    fill(0xF8);
    T0CONbits.T0PS = 5;
    CHECK(__pic18_sfr[0xFD5] == 0xFD);
    CHECK(T0CONbits.T0PS2 == 1 && T0CONbits.T0PS1 == 0 && T0CONbits.T0PS0 == 1);
    fill(0);
    ADCON0bits.CHS = 4;
    CHECK(__pic18_sfr[0xFC2] == 4 << 3);
    T2CONbits.TOUTPS = 0xF;
    CHECK(__pic18_sfr[0xFCA] == 0xF << 3);
}

static void test_alternate_names(void) {
    fill(0);
    ADCON0bits.GO = 1;
    CHECK(__pic18_sfr[0xFC2] == 0x04);
    CHECK(ADCON0bits.GO_DONE && ADCON0bits.DONE && ADCON0bits.GO_NOT_DONE && ADCON0bits.GO_nDONE);
    CHECK(ADCON0bits.NOT_DONE && ADCON0bits.nDONE);
    PIR3bits.RX1IF = 1; /* alternate name of RXB1IF */
    CHECK(__pic18_sfr[0xFA4] == 0x02);
    INTCON2bits.nRBPU = 1;
    CHECK(__pic18_sfr[0xFF1] == 0x80 && INTCON2bits.NOT_RBPU && INTCON2bits.RBPU);
    PORTBbits.RB0 = 1; /* RB0_PORTB in the .inc */
    CHECK(__pic18_sfr[0xF81] == 0x01);
}

static void test_register_aliases(void) {
    fill(0);
    TRISC = 0x5A;
    CHECK(__pic18_sfr[0xF94] == 0x5A);
    CHECK(DDRC == 0x5A && TRISCbits.TRISC1 && DDRCbits.RC1 && !TRISCbits.TRISC0);
    INTCON1bits.GIE = 1;
    CHECK(INTCON == 0x80);
    RXB0CON = 0x80;
    CHECK(__pic18_sfr[0xF60] == 0x80 && RXB0CONbits.RXFUL);
    CHECK(&PC == &PCL);
}

static void test_16bit_names(void) {
    fill(0);
    TMR1 = 0x1234;
    CHECK(__pic18_sfr[0xFCE] == 0x34 && __pic18_sfr[0xFCF] == 0x12);
    FSR0 = 0x0ABC; /* odd address: FSR0L is 0xFE9 */
    CHECK(__pic18_sfr[0xFE9] == 0xBC && __pic18_sfr[0xFEA] == 0x0A);
    ADRESL = 0xFF;
    ADRESH = 0x03;
    CHECK(ADRES == 0x3FF);
    CHECK(&TMR0 == (volatile void *)&TMR0L && &TMR3 == (volatile void *)&TMR3L);
    CHECK(&CCPR1 == (volatile void *)&CCPR1L && &PROD == (volatile void *)&PRODL);
    CHECK(sizeof(TMR0) == 2 && sizeof(TMR0L) == 1);
}

static unsigned long delayed, nops, clrwdts;
void __pic18_delay(unsigned long cycles) { delayed += cycles; }
void __pic18_nop(void) { ++nops; }
void __pic18_clrwdt(void) { ++clrwdts; }

static unsigned char placed __at(0x100);
void __section("isr") __interrupt(high_priority) high_isr(void) {}
void __interrupt(low_priority) low_isr(void) {}

static void test_xc_idioms(void) {
    fill(0);
    ei();
    CHECK(INTCONbits.GIE == 1);
    di();
    CHECK(INTCONbits.GIE == 0);
    Nop();
    NOP();
    CLRWDT();
    ClrWdt();
    CHECK(nops == 2 && clrwdts == 2);
    __delay_ms(2); /* 40 MHz: 10 000 Tcy per ms */
    __delay_us(3);
    _delay(7);
    CHECK(delayed == 20000 + 30 + 7);
    __bit b = 2;
    CHECK(b == 1);
    CHECK(placed == 0);
}

int main(void) {
    test_single_bits();
    test_multibit_fields();
    test_alternate_names();
    test_register_aliases();
    test_16bit_names();
    test_xc_idioms();
    if (failures)
        fprintf(stderr, "%d check(s) failed\n", failures);
    return failures != 0;
}
