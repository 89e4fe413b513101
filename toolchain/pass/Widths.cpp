#include "Widths.h"

#include "llvm/ADT/Triple.h"
#include "llvm/Analysis/ValueTracking.h"
#include "llvm/IR/Constants.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/Module.h"
#include "llvm/Support/KnownBits.h"

#include <algorithm>

using namespace llvm;

namespace pic18 {
namespace {

// Data addresses are 16 bits on the PIC18: an index needs no more.
constexpr unsigned PointerBits = 16;

unsigned bitsOf(const Value &V) { return V.getType()->getScalarSizeInBits(); }

} // namespace

Widths::Widths(Function &F)
    : DT(F), LI(DT), AC(F), TLII(Triple(F.getParent()->getTargetTriple())), TLI(TLII, &F), SE(F, TLI, AC, DT, LI),
      DB(F, AC, DT), DL(F.getParent()->getDataLayout()) {}

// The fewest bits that hold V's value read as unsigned, as signed, or the
// better of the two, from what is known of its bits and, for loop counters,
// of its range.
unsigned Widths::significant(const Value &V, Reading R) const {
    unsigned Bits = bitsOf(V);
    if (!V.getType()->isIntOrIntVectorTy() || Bits == 0)
        return Bits;
    unsigned AsUnsigned = Bits, AsSigned = Bits;
    if (auto *C = dyn_cast<ConstantInt>(&V)) {
        AsUnsigned = C->getValue().getActiveBits();
        AsSigned = C->getValue().getMinSignedBits();
    } else {
        auto *I = dyn_cast<Instruction>(&V);
        AsUnsigned = Bits - computeKnownBits(&V, DL, 0, &AC, I, &DT).countMinLeadingZeros();
        AsSigned = Bits - ComputeNumSignBits(&V, DL, 0, &AC, I, &DT) + 1;
        // Ranges undo host widening only: an 8- or 16-bit type is the C
        // type, which the PIC18 compilers compute at whatever its range.
        if (Bits > 16 && SE.isSCEVable(V.getType())) {
            const SCEV *S = SE.getSCEV(const_cast<Value *>(&V));
            AsUnsigned = std::min(AsUnsigned, SE.getUnsignedRange(S).getUnsignedMax().getActiveBits());
            AsSigned = std::min(AsSigned, SE.getSignedRange(S).getMinSignedBits());
        }
    }
    unsigned Best = R == Reading::Unsigned ? AsUnsigned
                    : R == Reading::Signed ? AsSigned
                                           : std::min(AsUnsigned, AsSigned);
    return std::max(1u, Best);
}

// The highest bit any user reads, plus one; an address index reads at most
// a pointer's bits.
unsigned Widths::demanded(const Instruction &I) const {
    unsigned Bits = bitsOf(I), Most = 0;
    if (!I.getType()->isIntOrIntVectorTy())
        return Bits;
    for (const Use &U : I.uses()) {
        if (isa<GetElementPtrInst>(U.getUser()) && U.getOperandNo() > 0) {
            Most = std::max(Most, std::min(Bits, PointerBits));
            continue;
        }
        auto *User = dyn_cast<Instruction>(U.getUser());
        if (!User || !User->getType()->isIntOrIntVectorTy() || isa<PHINode>(User)) {
            Most = Bits; // memory, calls, returns, phis: the whole value
            break;
        }
        Most = std::max(Most, DB.getDemandedBits(const_cast<Use *>(&U)).getActiveBits());
    }
    return std::max(1u, Most);
}

unsigned Widths::ofResult(const Instruction &I) const {
    unsigned Bits = bitsOf(I);
    switch (I.getOpcode()) {
    case Instruction::Add:
    case Instruction::Sub:
    case Instruction::Mul:
    case Instruction::And:
    case Instruction::Or:
    case Instruction::Xor:
    case Instruction::Shl:
    case Instruction::PHI:
        // The low k bits of the result need only the low k bits of the
        // operands (a phi's are its inputs'): k is what the users demand or
        // what the value can hold.
        return std::min({Bits, demanded(I), significant(I)});
    case Instruction::LShr:
    case Instruction::AShr: {
        // The result's bits come from higher up in the operand.
        Reading R = I.getOpcode() == Instruction::LShr ? Reading::Unsigned : Reading::Signed;
        unsigned Operand = significant(*I.getOperand(0), R);
        if (auto *Amount = dyn_cast<ConstantInt>(I.getOperand(1)))
            Operand = std::min<uint64_t>(Operand, demanded(I) + Amount->getLimitedValue(Bits));
        return std::min(Bits, Operand);
    }
    case Instruction::UDiv:
    case Instruction::URem: return std::min(Bits, operands(I, Reading::Unsigned));
    case Instruction::SDiv:
    case Instruction::SRem: return std::min(Bits, operands(I, Reading::Signed));
    case Instruction::ICmp: {
        auto P = cast<ICmpInst>(I).getPredicate();
        return operands(I, ICmpInst::isEquality(P) ? Reading::Either
                           : ICmpInst::isSigned(P) ? Reading::Signed
                                                   : Reading::Unsigned);
    }
    default: return std::min(Bits, demanded(I));
    }
}

// Both operands read the same way: the wider of the two.
unsigned Widths::operands(const Instruction &I, Reading R) const {
    return std::max(significant(*I.getOperand(0), R), significant(*I.getOperand(1), R));
}

unsigned Widths::ofOperand(const Value &V) const { return std::min(bitsOf(V), significant(V)); }

} // namespace pic18
