/* Firmware-side runtime stub, compiled (without the pass) into every firmware
 * shared object.  It owns the per-instance globals the pass refers to and
 * forwards simulator calls through the table the loader installs. */
#include "pic18_abi.h"

#include <stddef.h>

#define EXPORT __attribute__((visibility("default")))
#define STR(x) STR_(x)
#define STR_(x) #x

/* Not static: the simulator writes it, which this file cannot see. */
__attribute__((visibility("hidden"), aligned(PIC18_RT_PAGE))) struct pic18_rt_area __pic18_rt_area;
/* Both names are exported as symbols inside the area.  The clock is
 * protected (not preemptible): the pass references it directly (RIP-relative,
 * no GOT load) on every cost segment. */
__asm__(".globl __pic18_rt\n\t.type __pic18_rt, @object\n\t.size __pic18_rt, 8\n\t"
        ".set __pic18_rt, __pic18_rt_area\n\t"
        ".globl __pic18_clock\n\t.protected __pic18_clock\n\t.type __pic18_clock, @object\n\t"
        ".size __pic18_clock, 16\n\t.set __pic18_clock, __pic18_rt_area + " STR(PIC18_RT_PAGE));

EXPORT volatile uint8_t __pic18_sfr[PIC18_DATA_SIZE];

/* Most reads are of plain registers (PIR1 alone, polled by every ISR, is
 * half of them on the robot): the value, without a call into the simulator. */
uint8_t __pic18_sfr_read(uint16_t addr) {
    const struct pic18_rt *rt = __pic18_rt_area.rt;
    uint16_t i = (uint16_t)(addr - PIC18_SFR_FIRST);
    if (i < PIC18_DATA_SIZE - PIC18_SFR_FIRST) {
        const uint8_t *value = rt->plain[i];
        if (value)
            return *value;
    }
    return rt->read(rt->ctx, addr);
}

void __pic18_sfr_write(uint16_t addr, uint8_t value) {
    __pic18_rt_area.rt->write(__pic18_rt_area.rt->ctx, addr, value);
}

void __pic18_sync(void) { __pic18_rt_area.rt->sync(__pic18_rt_area.rt->ctx); }

void __pic18_spin(const struct pic18_spin_loop *loop) { __pic18_rt_area.rt->spin(__pic18_rt_area.rt->ctx, loop); }

/* Offset of p inside SFR space, or -1 when p points elsewhere. */
static long sfr_offset(const volatile void *p) {
    ptrdiff_t off = (const volatile uint8_t *)p - __pic18_sfr;
    return (off >= 0 && off < (ptrdiff_t)PIC18_DATA_SIZE) ? (long)off : -1;
}

static void check_sfr(long off, uint32_t size) {
    if (off < (long)PIC18_SFR_FIRST || off + (long)size > (long)PIC18_DATA_SIZE)
        __pic18_rt_area.rt->fault(__pic18_rt_area.rt->ctx, "pointer access to data memory outside SFR space");
    if (size != 1 && size != 2 && size != 4)
        __pic18_rt_area.rt->fault(__pic18_rt_area.rt->ctx, "SFR access through a pointer of unsupported width");
}

/* A pointer made from a PIC18 data address ((volatile char *)0xF80) is no
 * host address: stop with a clear fault instead of a segmentation fault. */
static void check_host_pointer(const volatile void *p) {
    if ((uintptr_t)p < 0x10000u)
        __pic18_rt_area.rt->fault(__pic18_rt_area.rt->ctx, "access through a pointer made from a PIC18 data address: "
                                                           "take the address of the register by name (&PORTB) instead");
}

/* Multi-byte SFR accesses go low byte first on reads and high byte first on
 * writes, the order XC8 uses for TMR1/TMR3/ADRES (see docs/architecture.md). */
uint64_t __pic18_dyn_load(const volatile void *p, uint32_t size) {
    long off = sfr_offset(p);
    if (off < 0) {
        check_host_pointer(p);
        switch (size) {
        case 1: return *(const volatile uint8_t *)p;
        case 2: return *(const volatile uint16_t *)p;
        case 4: return *(const volatile uint32_t *)p;
        default: return *(const volatile uint64_t *)p;
        }
    }
    check_sfr(off, size);
    uint64_t v = 0;
    for (uint32_t i = 0; i < size; ++i)
        v |= (uint64_t)__pic18_sfr_read((uint16_t)(off + i)) << (8 * i);
    return v;
}

void __pic18_dyn_store(volatile void *p, uint64_t value, uint32_t size) {
    long off = sfr_offset(p);
    if (off < 0) {
        check_host_pointer(p);
        switch (size) {
        case 1: *(volatile uint8_t *)p = (uint8_t)value; return;
        case 2: *(volatile uint16_t *)p = (uint16_t)value; return;
        case 4: *(volatile uint32_t *)p = (uint32_t)value; return;
        default: *(volatile uint64_t *)p = value; return;
        }
    }
    check_sfr(off, size);
    for (uint32_t i = size; i-- > 0;)
        __pic18_sfr_write((uint16_t)(off + i), (uint8_t)(value >> (8 * i)));
}
