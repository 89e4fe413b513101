/* The contract between a firmware shared object built by pic18-cc and the
 * simulator that loads it.  Plain C so that both the firmware runtime stub
 * (C, compiled into every firmware) and the simulator (C++) include it.
 *
 * What the LLVM pass emits into firmware code:
 *   - at each cost segment:   __pic18_clock.cycles += k;
 *                             if (__pic18_clock.cycles >= __pic18_clock.horizon) __pic18_sync();
 *   - each SFR byte access:   __pic18_sfr_read(addr) / __pic18_sfr_write(addr, value)
 *   - a volatile access through a pointer it cannot resolve:
 *                             __pic18_dyn_load(ptr, size) / __pic18_dyn_store(ptr, value, size)
 *   - at a spin-loop header:  __pic18_spin(&loop_descriptor)
 *   - the entry points renamed: __pic18_main, __pic18_isr_high, __pic18_isr_low
 *   - the marker global:      __pic18_pass_info (a struct pic18_pass_info)
 * The stub (pic18_fwrt.c) defines the globals and forwards the calls through
 * the function table the loader installs in __pic18_rt (a read of a plain
 * register it answers from the table's pointer to the value). */
#ifndef PIC18_ABI_H
#define PIC18_ABI_H

#include <stdint.h>

#define PIC18_ABI_VERSION 4u
#define PIC18_PASS_MAGIC 0x50313853u /* "S81P" */

/* SFR space is modelled as the top of the 4 KiB data memory: 0xF00..0xFFF on
 * the PIC18F258.  Firmware addresses registers as __pic18_sfr[addr]. */
#define PIC18_DATA_SIZE 0x1000u
#define PIC18_SFR_FIRST 0xF00u

struct pic18_clock {
    uint64_t cycles;  /* Tcy elapsed on this MCU, including the current segment */
    uint64_t horizon; /* the cycle at which the simulator must get control */
};

/* One per spin loop the pass found: a loop with no side effects whose every
 * iteration costs iter_cost Tcy and reads only the SFRs listed.  checks: the
 * horizon checks in its blocks (1: the header's, where __pic18_spin is, is
 * the only place the loop can hand control back). */
struct pic18_spin_loop {
    uint32_t iter_cost;
    uint32_t checks;
    uint32_t n_sfr_reads;
    const uint16_t *sfr_reads; /* addresses the loop reads, n_sfr_reads of them */
};

struct pic18_pass_info {
    uint32_t magic;       /* PIC18_PASS_MAGIC */
    uint32_t abi_version; /* PIC18_ABI_VERSION */
    const char *profile;  /* cost profile name, e.g. "xc8-pro" */
    uint32_t has_isr_high;
    uint32_t has_isr_low;
};

/* The simulator's own state inside a firmware, on pages of its own: the
 * pointer to the runtime table (__pic18_rt, made read-only once the loader
 * has installed it), the clock (__pic18_clock, written by firmware code) on
 * the next page, and an inaccessible guard page after it.  A firmware array
 * overrun into them faults instead of silently corrupting the simulation. */
#define PIC18_RT_PAGE 4096
struct pic18_rt_area {
    const struct pic18_rt *rt;
    uint8_t pad_rt[PIC18_RT_PAGE - sizeof(const struct pic18_rt *)];
    struct pic18_clock clock;
    uint8_t pad_clock[PIC18_RT_PAGE - sizeof(struct pic18_clock)];
    uint8_t guard[PIC18_RT_PAGE];
};

/* Filled by the loader, one per firmware instance. */
struct pic18_rt {
    uint32_t abi_version;
    void *ctx;
    uint8_t (*read)(void *ctx, uint16_t addr);
    void (*write)(void *ctx, uint16_t addr, uint8_t value);
    void (*sync)(void *ctx);
    void (*spin)(void *ctx, const struct pic18_spin_loop *loop);
    void (*fault)(void *ctx, const char *message); /* does not return */
    /* By SFR (addr - PIC18_SFR_FIRST): where the value of a register that a
     * read only returns lives (no read hook), or null; never null itself.
     * __pic18_sfr_read returns such a value without a call. */
    const uint8_t *const *plain;
};

#endif
