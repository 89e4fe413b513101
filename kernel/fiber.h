// A cooperative thread with its own stack, switched in user space through
// Boost.Context's fcontext (no system call per switch).  The firmware of each
// MCU runs on one; the scheduler resumes it and it yields back.
#pragma once

#include <boost/context/detail/fcontext.hpp>

#include <cstddef>
#include <functional>
#include <memory>

namespace pic18 {

class Fiber {
public:
    // body runs on the fiber's stack; it must never return (yield forever instead).
    Fiber(std::function<void()> body, std::size_t stack_bytes = 512 * 1024);
    ~Fiber();
    Fiber(const Fiber &) = delete;
    Fiber &operator=(const Fiber &) = delete;

    // From the scheduler: run the fiber until it yields.
    void resume();
    // From inside the fiber: return control to whoever resumed it.
    void yield();
    bool running() const { return inside_; }

private:
    static void entry(boost::context::detail::transfer_t t);

    std::function<void()> body_;
    std::unique_ptr<std::byte[]> stack_;
    std::size_t stack_bytes_;
    boost::context::detail::fcontext_t self_ = nullptr;
    boost::context::detail::fcontext_t caller_ = nullptr;
    bool inside_ = false;
};

} // namespace pic18
