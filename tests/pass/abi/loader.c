/* Loads the ABI test firmware the way the simulator does (dlopen, the fixed
 * symbols, a pic18_rt table) and checks what the pass emitted: the marker,
 * the entry points, the SFR accesses in program order, and the cycle at
 * which each happens under the default profile. */
#include "pic18_abi.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct access {
    char op;
    uint16_t addr;
    uint8_t value;
    uint64_t cycle;
};

static struct pic18_clock *clock_;
static struct access trace[16];
static unsigned traced;
static int failures;

static void record(char op, uint16_t addr, uint8_t value) {
    if (traced < sizeof trace / sizeof trace[0])
        trace[traced++] = (struct access){op, addr, value, clock_->cycles};
}

static uint8_t rt_read(void *ctx, uint16_t addr) {
    (void)ctx;
    record('R', addr, 0x77);
    return 0x77;
}

static void rt_write(void *ctx, uint16_t addr, uint8_t value) {
    (void)ctx;
    record('W', addr, value);
}

static void rt_sync(void *ctx) { (void)ctx; }
static void rt_spin(void *ctx, const struct pic18_spin_loop *loop) { (void)ctx, (void)loop; }

static void rt_fault(void *ctx, const char *message) {
    (void)ctx;
    fprintf(stderr, "fault: %s\n", message);
    exit(1);
}

static void expect(int ok, const char *what) {
    if (!ok) {
        fprintf(stderr, "FAIL: %s\n", what);
        failures++;
    }
}

static void *need(void *handle, const char *name) {
    void *p = dlsym(handle, name);
    if (!p) {
        fprintf(stderr, "FAIL: no symbol %s\n", name);
        exit(1);
    }
    return p;
}

/* Checks trace[first..] against the expected accesses, in order. */
static void expect_trace(unsigned first, const struct access *want, unsigned n) {
    for (unsigned i = 0; i < n; ++i) {
        const struct access *got = &trace[first + i];
        if (first + i >= traced || got->op != want[i].op || got->addr != want[i].addr ||
            got->value != want[i].value || got->cycle != want[i].cycle) {
            fprintf(stderr, "FAIL: access %u: want %c %03X=%02X at %llu, got %c %03X=%02X at %llu\n", first + i,
                    want[i].op, want[i].addr, want[i].value, (unsigned long long)want[i].cycle, got->op, got->addr,
                    got->value, (unsigned long long)got->cycle);
            failures++;
        }
    }
}

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: %s FW.so\n", argv[0]);
        return 2;
    }
    void *fw = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!fw) {
        fprintf(stderr, "FAIL: %s\n", dlerror());
        return 1;
    }
    const struct pic18_pass_info *info = need(fw, "__pic18_pass_info");
    expect(info->magic == PIC18_PASS_MAGIC, "pass_info magic");
    expect(info->abi_version == PIC18_ABI_VERSION, "pass_info ABI version");
    expect(strcmp(info->profile, "xc8-pro") == 0, "pass_info profile xc8-pro");
    expect(info->has_isr_high && info->has_isr_low, "pass_info has both ISRs (the strong copy won)");

    clock_ = need(fw, "__pic18_clock");
    clock_->horizon = UINT64_MAX;
    static const uint8_t *plain[PIC18_DATA_SIZE - PIC18_SFR_FIRST];
    static const struct pic18_rt rt = {PIC18_ABI_VERSION, NULL, rt_read, rt_write, rt_sync, rt_spin, rt_fault, plain};
    *(const struct pic18_rt **)need(fw, "__pic18_rt") = &rt;
    void (*entry)(void) = (void (*)(void))need(fw, "__pic18_main");
    void (*isr_high)(void) = (void (*)(void))need(fw, "__pic18_isr_high");
    void (*isr_low)(void) = (void (*)(void))need(fw, "__pic18_isr_low");

    /* Each access happens at the cycle its instruction completes. */
    entry();
    static const struct access main_trace[] = {
        {'W', 0xF93, 0x00, 1}, {'W', 0xF8A, 0x5A, 3}, {'W', 0xFCF, 0x12, 5},
        {'W', 0xFCE, 0x34, 7}, {'R', 0xF81, 0x77, 8}, {'W', 0xF8B, 0x77, 9},
    };
    expect_trace(0, main_trace, 6);
    expect(traced == 6, "main makes six SFR accesses");
    expect(clock_->cycles == 10, "main costs 10 Tcy");

    isr_high();
    static const struct access high_trace[] = {{'R', 0xF8B, 0x77, 16}, {'W', 0xF8B, 0x77 | 1, 16}};
    expect_trace(6, high_trace, 2);
    expect(clock_->cycles == 22, "high ISR: prologue 5 + BSF 1 + epilogue 6");

    isr_low();
    static const struct access low_trace[] = {{'R', 0xF8B, 0x77, 33}, {'W', 0xF8B, 0x77 & ~2, 33}};
    expect_trace(8, low_trace, 2);
    expect(clock_->cycles == 44, "low ISR: prologue 10 + BCF 1 + epilogue 11");

    /* LATC plain: the stub reads its value where the table points, with no
     * call; the cycles are the pass's, the same as before. */
    static const uint8_t latc = 0x10;
    plain[0xF8B - PIC18_SFR_FIRST] = &latc;
    isr_high();
    static const struct access plain_trace[] = {{'W', 0xF8B, 0x10 | 1, 50}};
    expect_trace(10, plain_trace, 1);
    expect(traced == 11, "a plain register's read makes no call");
    expect(clock_->cycles == 56, "high ISR again: 12 Tcy");
    return failures ? 1 : 0;
}
