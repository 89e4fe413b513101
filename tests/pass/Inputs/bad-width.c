extern volatile unsigned char __pic18_sfr[4096];
#define TMR0_64 (*(volatile unsigned long long *)&__pic18_sfr[0xFD6])

unsigned long long foo(void) {
    return TMR0_64;
}

void main(void) {}
