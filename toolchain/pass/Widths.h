// The width in bits at which a PIC18 compiler would compute an integer value.
// The host's IR computes at host widths: C's integer promotions make 8-bit
// code 32-bit (int), IndVarSimplify widens loop counters to 64 bits for
// addressing, pointers are 64-bit. A PIC18 compiler computes at 8/16 bits
// wherever the value needs no more, so the cost model charges an operation at
// the narrowest of: its type; the bits its users demand (DemandedBits); the
// bits its value can have (KnownBits, sign bits, ScalarEvolution's ranges of
// loop counters). docs/cost-model.md, "Widths", has the rule with examples.
#pragma once

#include "llvm/Analysis/AssumptionCache.h"
#include "llvm/Analysis/DemandedBits.h"
#include "llvm/Analysis/LoopInfo.h"
#include "llvm/Analysis/ScalarEvolution.h"
#include "llvm/Analysis/TargetLibraryInfo.h"
#include "llvm/IR/Dominators.h"

namespace llvm {
class Function;
class Instruction;
class Value;
} // namespace llvm

namespace pic18 {

class Widths {
public:
    explicit Widths(llvm::Function &F);

    // Bits needed to compute I: for an operation, the narrower of what its
    // result's users demand and what its operands and result can hold.
    unsigned ofResult(const llvm::Instruction &I) const;
    // Bits an operand V of I carries into I (compares, extensions, indices).
    unsigned ofOperand(const llvm::Value &V) const;
    // BB is a loop's header: its phis carry values around the loop.
    bool isLoopHeader(const llvm::BasicBlock &BB) const { return LI.isLoopHeader(&BB); }

private:
    enum class Reading { Unsigned, Signed, Either };
    unsigned significant(const llvm::Value &V, Reading R = Reading::Either) const;
    unsigned operands(const llvm::Instruction &I, Reading R) const;
    unsigned demanded(const llvm::Instruction &I) const;

    llvm::DominatorTree DT;
    llvm::LoopInfo LI;
    mutable llvm::AssumptionCache AC;
    llvm::TargetLibraryInfoImpl TLII;
    llvm::TargetLibraryInfo TLI;
    mutable llvm::ScalarEvolution SE;
    mutable llvm::DemandedBits DB;
    const llvm::DataLayout &DL;
};

} // namespace pic18
