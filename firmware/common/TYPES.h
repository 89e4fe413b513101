/* TYPES: the basic types of the PhUA firmware (manual: bool, byte, word,
 * dword).  Fixed widths on purpose: the simulator build runs on a host
 * whose int is 32 bits, XC8's is 16: modules use short for XC8's int. */
#ifndef PHUA_TYPES_H
#define PHUA_TYPES_H

typedef enum { false = 0, true = 1 } bool;
typedef unsigned char byte;          /* 8 bits */
typedef unsigned short word;         /* 16 bits */
#if defined(__XC8) || defined(__SDCC)
typedef unsigned long dword;         /* 32 bits */
typedef signed long sdword;          /* 32 bits, signed */
#else
typedef unsigned int dword;          /* 32 bits on the simulator's host */
typedef signed int sdword;
#endif

#endif
