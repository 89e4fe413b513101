/* The declarations of the generated xc.h that tiny.c needs. */
extern volatile unsigned char __pic18_sfr[4096];
#define LATB (__pic18_sfr[0xF8A])
void __pic18_nop(void);
#define Nop() __pic18_nop()
