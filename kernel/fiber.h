// A cooperative thread with its own stack, switched in user space through
// Boost.Context's fcontext (no system call per switch).  The firmware of each
// MCU runs on one; the scheduler resumes it and it yields back.
//
// The stack has an inaccessible guard page below it, and a synchronous
// signal on the fiber (a bad access, a division by zero, the guard page
// touched) in code outside the simulator's own program ends the fiber:
// resume() then throws FiberFault on the scheduler's side.  A signal in the
// simulator's own code is a simulator bug and keeps its default action.
#pragma once

#include <boost/context/detail/fcontext.hpp>

#include <csetjmp>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace pic18 {

// What ended a fiber: the signal, its code, the faulting data address and
// the code address it happened at.
struct FiberFault : std::runtime_error {
    FiberFault(int signo, int code, uintptr_t address, uintptr_t pc, bool stack_overflow);
    int signo, code;
    uintptr_t address, pc;
    bool stack_overflow;
};

class Fiber {
public:
    static constexpr std::size_t kDefaultStackBytes = 512 * 1024;

    // body runs on the fiber's stack; it must never return (yield forever instead).
    explicit Fiber(std::function<void()> body, std::size_t stack_bytes = kDefaultStackBytes);
    ~Fiber();
    Fiber(const Fiber &) = delete;
    Fiber &operator=(const Fiber &) = delete;

    // From the scheduler: run the fiber until it yields.  Throws FiberFault
    // if it faulted; a faulted fiber cannot be resumed again.
    void resume();
    // From inside the fiber: return control to whoever resumed it.
    void yield();
    bool running() const { return inside_; }
    std::size_t stack_bytes() const { return stack_bytes_; }

private:
    static void entry(boost::context::detail::transfer_t t);
    static void on_signal(int signo, siginfo_t *info, void *context);

    std::function<void()> body_;
    std::byte *mapping_ = nullptr; // guard page, then the stack
    std::size_t mapping_bytes_ = 0, stack_bytes_ = 0;
    boost::context::detail::fcontext_t self_ = nullptr;
    boost::context::detail::fcontext_t caller_ = nullptr;
    bool inside_ = false, dead_ = false;
    sigjmp_buf trap_;
    int signo_ = 0, code_ = 0;
    uintptr_t address_ = 0, pc_ = 0;
    bool overflow_ = false;
    // Under ThreadSanitizer: the fiber's context and its resumer's, so that
    // it follows the switches between stacks.
    void *tsan_self_ = nullptr, *tsan_caller_ = nullptr;
};

} // namespace pic18
