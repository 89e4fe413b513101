// Compile-time errors raised by the pass. They go through LLVMContext so that
// clang reports them as ordinary errors (with a source caret when it can) and
// fails the compilation; opt prints them and exits.
#pragma once

#include "llvm/ADT/Twine.h"

namespace llvm {
class Function;
class Instruction;
class LLVMContext;
} // namespace llvm

namespace pic18 {

// "pic18-pass: <What> in function <f> (<file>:<line>): <Why>"
void reportError(const llvm::Instruction &I, const llvm::Twine &What, const llvm::Twine &Why);
void reportError(const llvm::Function &F, const llvm::Twine &What, const llvm::Twine &Why);
// An error that belongs to no function (a bad cost table): "pic18-pass: <Message>"
void reportError(llvm::LLVMContext &Ctx, const llvm::Twine &Message);

} // namespace pic18
