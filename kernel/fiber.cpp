#include "kernel/fiber.h"

#include <link.h>
#include <sys/mman.h>
#include <ucontext.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
#endif

namespace pic18 {

namespace bc = boost::context::detail;

namespace {

// ThreadSanitizer's bookkeeping of a switch to another stack (a sanitizer
// build only: scripts/tsan-check).
void *tsan_create() {
#if defined(__SANITIZE_THREAD__)
    return __tsan_create_fiber(0);
#else
    return nullptr;
#endif
}
void tsan_destroy([[maybe_unused]] void *fiber) {
#if defined(__SANITIZE_THREAD__)
    __tsan_destroy_fiber(fiber);
#endif
}
void *tsan_current() {
#if defined(__SANITIZE_THREAD__)
    return __tsan_get_current_fiber();
#else
    return nullptr;
#endif
}
void tsan_switch([[maybe_unused]] void *fiber) {
#if defined(__SANITIZE_THREAD__)
    __tsan_switch_to_fiber(fiber, 0);
#endif
}

thread_local Fiber *t_current = nullptr;

// The executable code of the simulator's own program (not of the firmware
// shared objects or of the C library): a fault there is a simulator bug.
struct Range {
    uintptr_t lo, hi;
};
Range g_own_code[8];
int g_own_ranges = 0;

int find_own_code(dl_phdr_info *info, size_t, void *) {
    for (int i = 0; i < info->dlpi_phnum && g_own_ranges < 8; ++i) {
        const ElfW(Phdr) &p = info->dlpi_phdr[i];
        if (p.p_type == PT_LOAD && (p.p_flags & PF_X))
            g_own_code[g_own_ranges++] = {info->dlpi_addr + p.p_vaddr, info->dlpi_addr + p.p_vaddr + p.p_memsz};
    }
    return 1; // the first object listed is the program itself
}

bool in_own_code(uintptr_t pc) {
    for (int i = 0; i < g_own_ranges; ++i)
        if (pc >= g_own_code[i].lo && pc < g_own_code[i].hi)
            return true;
    return false;
}

uintptr_t pc_of(void *context) {
    auto *uc = static_cast<ucontext_t *>(context);
#if defined(__x86_64__)
    return static_cast<uintptr_t>(uc->uc_mcontext.gregs[REG_RIP]);
#elif defined(__aarch64__)
    return static_cast<uintptr_t>(uc->uc_mcontext.pc);
#endif
}

std::size_t page_size() { return static_cast<std::size_t>(sysconf(_SC_PAGESIZE)); }

// A stack overflow runs the handler on a stack of its own.
void use_signal_stack() {
    thread_local bool done = false;
    if (done)
        return;
    constexpr std::size_t kBytes = 64 * 1024;
    stack_t ss{};
    ss.ss_sp = std::malloc(kBytes);
    ss.ss_size = kBytes;
    if (!ss.ss_sp || sigaltstack(&ss, nullptr) != 0) {
        std::perror("pic18sim: sigaltstack");
        std::abort();
    }
    done = true;
}

std::string describe(int signo, int code, uintptr_t address, bool stack_overflow) {
    char hex[32];
    std::snprintf(hex, sizeof hex, "0x%lx", static_cast<unsigned long>(address));
    if (stack_overflow)
        return "stack overflow (unbounded recursion?)";
    switch (signo) {
    case SIGSEGV:
        if (address < 4096)
            return std::string("null pointer access (address ") + hex + ")";
        return std::string(code == SEGV_ACCERR ? "access to protected memory at " : "access to unmapped memory at ") +
               hex;
    case SIGBUS: return std::string("bus error at ") + hex;
    case SIGFPE:
        if (code == FPE_INTDIV)
            return "integer division by zero";
        return code == FPE_INTOVF ? "integer overflow in a division" : "arithmetic exception";
    case SIGILL: return "illegal instruction (undefined behaviour reached, e.g. the end of a non-void function)";
    }
    return std::string("signal ") + std::to_string(signo);
}

} // namespace

FiberFault::FiberFault(int signo_, int code_, uintptr_t address_, uintptr_t pc_, bool stack_overflow_)
    : std::runtime_error(describe(signo_, code_, address_, stack_overflow_)), signo(signo_), code(code_),
      address(address_), pc(pc_), stack_overflow(stack_overflow_) {}

Fiber::Fiber(std::function<void()> body, std::size_t stack_bytes) : body_(std::move(body)) {
    std::size_t page = page_size();
    stack_bytes_ = (stack_bytes + page - 1) / page * page;
    mapping_bytes_ = stack_bytes_ + page;
    void *m = mmap(nullptr, mapping_bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
    if (m == MAP_FAILED)
        throw std::runtime_error(std::string("cannot allocate a fiber stack: ") + std::strerror(errno));
    mapping_ = static_cast<std::byte *>(m);
    if (mprotect(mapping_, page, PROT_NONE) != 0) {
        munmap(mapping_, mapping_bytes_);
        throw std::runtime_error(std::string("cannot protect a fiber stack: ") + std::strerror(errno));
    }
    // The stack grows down: fcontext takes the top address.
    self_ = bc::make_fcontext(mapping_ + mapping_bytes_, stack_bytes_, &Fiber::entry);
    tsan_self_ = tsan_create();
    static std::once_flag installed;
    std::call_once(installed, [] {
        dl_iterate_phdr(find_own_code, nullptr);
        struct sigaction sa {};
        sa.sa_sigaction = &Fiber::on_signal;
        sa.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_NODEFER;
        for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL})
            sigaction(s, &sa, nullptr);
    });
}

// A fiber whose body never finished is simply dropped with its stack: nothing
// on it owns resources (firmware frames are plain C; the simulator keeps no
// owning locals across a yield).
Fiber::~Fiber() {
    tsan_destroy(tsan_self_);
    munmap(mapping_, mapping_bytes_);
}

void Fiber::entry(bc::transfer_t t) {
    auto *self = static_cast<Fiber *>(t.data);
    self->caller_ = t.fctx;
    self->body_();
    std::fputs("pic18sim: internal error: a fiber body returned\n", stderr);
    std::abort();
}

// Only faults the kernel raised, in code that is not the simulator's, on a
// running fiber, end it; anything else takes the signal's default action.
void Fiber::on_signal(int signo, siginfo_t *info, void *context) {
    Fiber *f = t_current;
    auto address = reinterpret_cast<uintptr_t>(info->si_addr);
    uintptr_t pc = pc_of(context);
    bool overflow = f && address >= reinterpret_cast<uintptr_t>(f->mapping_) &&
                    address < reinterpret_cast<uintptr_t>(f->mapping_) + page_size();
    if (!f || info->si_code <= 0 || (!overflow && in_own_code(pc))) {
        signal(signo, SIG_DFL);
        raise(signo);
        return;
    }
    f->signo_ = signo, f->code_ = info->si_code, f->address_ = address, f->pc_ = pc, f->overflow_ = overflow;
    siglongjmp(f->trap_, 1);
}

void Fiber::resume() {
    if (dead_)
        throw std::logic_error("internal error: resuming a fiber that faulted");
    use_signal_stack();
    Fiber *outer = t_current;
    t_current = this;
    inside_ = true;
    tsan_caller_ = tsan_current();
    if (sigsetjmp(trap_, 0) != 0) {
        tsan_switch(tsan_caller_);
        t_current = outer;
        inside_ = false;
        dead_ = true;
        throw FiberFault(signo_, code_, address_, pc_, overflow_);
    }
    tsan_switch(tsan_self_);
    bc::transfer_t t = bc::jump_fcontext(self_, this);
    self_ = t.fctx;
    t_current = outer;
    inside_ = false;
}

void Fiber::yield() {
    tsan_switch(tsan_caller_);
    bc::transfer_t t = bc::jump_fcontext(caller_, this);
    caller_ = t.fctx;
}

} // namespace pic18
