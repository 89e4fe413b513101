#include "kernel/fiber.h"

#include <cstdio>
#include <cstdlib>

namespace pic18 {

namespace bc = boost::context::detail;

Fiber::Fiber(std::function<void()> body, std::size_t stack_bytes)
    : body_(std::move(body)), stack_(new std::byte[stack_bytes]), stack_bytes_(stack_bytes) {
    // The stack grows down: fcontext takes the top address.
    self_ = bc::make_fcontext(stack_.get() + stack_bytes_, stack_bytes_, &Fiber::entry);
}

// A fiber whose body never finished is simply dropped with its stack: nothing
// on it owns resources (firmware frames are plain C; the simulator keeps no
// owning locals across a yield).
Fiber::~Fiber() = default;

void Fiber::entry(bc::transfer_t t) {
    auto *self = static_cast<Fiber *>(t.data);
    self->caller_ = t.fctx;
    self->body_();
    std::fputs("pic18sim: internal error: a fiber body returned\n", stderr);
    std::abort();
}

void Fiber::resume() {
    inside_ = true;
    bc::transfer_t t = bc::jump_fcontext(self_, this);
    self_ = t.fctx;
    inside_ = false;
}

void Fiber::yield() {
    bc::transfer_t t = bc::jump_fcontext(caller_, this);
    caller_ = t.fctx;
}

} // namespace pic18
