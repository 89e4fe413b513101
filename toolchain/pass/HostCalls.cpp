#include "HostCalls.h"

#include "Diagnostics.h"

#include "llvm/ADT/STLExtras.h"
#include "llvm/ADT/StringRef.h"
#include "llvm/IR/InstIterator.h"
#include "llvm/IR/Instructions.h"

using namespace llvm;

namespace pic18 {
namespace {

// What ends, signals or replaces the process, or writes to its console.
constexpr const char *Forbidden[] = {
    "exit",     "_exit",  "_Exit",   "quick_exit", "abort",   "atexit", "at_quick_exit", "raise",
    "signal",   "kill",   "system",  "fork",       "execv",   "execve", "execvp",        "execl",
    "puts",     "printf", "vprintf", "putchar",    "fputs",   "fputc",  "putc",          "fprintf",
    "vfprintf", "fwrite", "perror",  "write",      "getchar", "gets",   "scanf",         "fflush",
};

} // namespace

void rejectHostCalls(const Function &F) {
    for (const Instruction &I : instructions(F)) {
        auto *Call = dyn_cast<CallBase>(&I);
        const Function *Callee = Call ? Call->getCalledFunction() : nullptr;
        if (!Callee || !Callee->isDeclaration() || !is_contained(Forbidden, Callee->getName()))
            continue;
        reportError(I, "call to " + Callee->getName() + "()",
                    "the PIC18 has no process to end and no console: firmware cannot call it");
    }
}

} // namespace pic18
