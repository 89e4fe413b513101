// Turns every access to SFR space into __pic18_sfr_read/_write calls, one per
// byte in program order (16/24/32-bit: reads low byte first, writes high byte
// first, as XC8 does for TMR1/TMR0), and every volatile access through a
// pointer of unknown target into __pic18_dyn_load/_store, which decide at run
// time. Non-volatile accesses through unknown pointers are left alone.
#pragma once

#include "Runtime.h"

namespace llvm {
class Function;
class Instruction;
class Value;
} // namespace llvm

namespace pic18 {

class SfrLowering {
public:
    explicit SfrLowering(Runtime &Rt) : Rt(Rt) {}
    void run(llvm::Function &F);

private:
    // Where a pointer may point.
    enum class Space { Ram, Sfr, Unknown };
    Space spaceOf(const llvm::Value *Ptr) const;
    bool constantAddress(const llvm::Value *Ptr, int64_t &Address) const;

    void visit(llvm::Instruction &I);
    void lowerSfrAccess(llvm::Instruction &I, llvm::Value *Ptr, llvm::Type *Ty);
    void lowerDynAccess(llvm::Instruction &I, llvm::Value *Ptr, llvm::Type *Ty);
    void reportSfrMisuse(llvm::Instruction &I, llvm::Value *Ptr);
    bool checkSfrAccess(llvm::Instruction &I, llvm::Value *Ptr, llvm::Type *Ty);
    llvm::Value *sfrAddress(llvm::Instruction &I, llvm::Value *Ptr);

    Runtime &Rt;
};

} // namespace pic18
