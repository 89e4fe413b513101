#include "Patterns.h"

#include "Runtime.h"

#include "llvm/IR/Constants.h"
#include "llvm/IR/Instructions.h"
#include "llvm/Support/MathExtras.h"

using namespace llvm;

namespace pic18 {

bool asAccess(const Instruction &I, Access &Out) {
    if (auto *L = dyn_cast<LoadInst>(&I); L && !L->isAtomic()) {
        Out = {L->getPointerOperand(), nullptr};
        return true;
    }
    if (auto *S = dyn_cast<StoreInst>(&I); S && !S->isAtomic()) {
        Out = {S->getPointerOperand(), S->getValueOperand()};
        return true;
    }
    auto *Call = dyn_cast<CallBase>(&I);
    if (!Call)
        return false;
    switch (classifyCall(*Call)) {
    case CallKind::SfrRead: Out = {Call->getArgOperand(0), nullptr}; return true;
    case CallKind::SfrWrite: Out = {Call->getArgOperand(0), Call->getArgOperand(1)}; return true;
    default: return false;
    }
}

static bool isRead(const Value *V, const Value *Location) {
    auto *I = dyn_cast<Instruction>(V);
    Access A;
    return I && asAccess(*I, A) && !A.Stored && A.Location == Location && I->hasOneUse();
}

const BinaryOperator *inPlaceUpdate(const Instruction &Write) {
    Access A;
    if (!asAccess(Write, A) || !A.Stored)
        return nullptr;
    auto *Op = dyn_cast<BinaryOperator>(A.Stored);
    if (!Op || !Op->hasOneUse() || Op->getParent() != Write.getParent())
        return nullptr;
    for (const Value *Operand : Op->operands())
        if (isRead(Operand, A.Location) && cast<Instruction>(Operand)->getParent() == Write.getParent())
            return Op;
    return nullptr;
}

const Instruction *inPlaceWriteOf(const Instruction &Read) {
    if (!Read.hasOneUse())
        return nullptr;
    auto *Op = dyn_cast<BinaryOperator>(Read.user_back());
    if (!Op || !Op->hasOneUse())
        return nullptr;
    auto *Write = cast<Instruction>(Op->user_back());
    return inPlaceUpdate(*Write) == Op ? Write : nullptr;
}

bool isInPlaceOp(const BinaryOperator &Op) {
    return Op.hasOneUse() && inPlaceUpdate(*cast<Instruction>(Op.user_back())) == &Op;
}

bool isSingleBitOp(const BinaryOperator &Op) {
    auto *C = dyn_cast<ConstantInt>(Op.getOperand(1));
    if (!C || !Op.getType()->isIntegerTy(8))
        return false;
    uint64_t Mask = C->getZExtValue();
    switch (Op.getOpcode()) {
    case Instruction::Or:
    case Instruction::Xor: return isPowerOf2_64(Mask);
    case Instruction::And: return isPowerOf2_64(~Mask & 0xFF);
    default: return false;
    }
}

bool isBitTest(const BinaryOperator &And) {
    auto *Mask = dyn_cast<ConstantInt>(And.getOperand(1));
    if (And.getOpcode() != Instruction::And || !Mask || !Mask->getValue().isPowerOf2() || And.use_empty())
        return false;
    for (const User *U : And.users()) {
        auto *Cmp = dyn_cast<ICmpInst>(U);
        auto *Zero = Cmp ? dyn_cast<Constant>(Cmp->getOperand(1)) : nullptr;
        if (!Cmp || !Cmp->isEquality() || Cmp->getOperand(0) != &And || !Zero || !Zero->isNullValue())
            return false;
    }
    return true;
}

bool isBitTestOfRead(const BinaryOperator &And) {
    const Value *Operand = And.getOperand(0);
    auto *I = dyn_cast<Instruction>(Operand);
    Access A;
    return isBitTest(And) && I && I->hasOneUse() && asAccess(*I, A) && !A.Stored;
}

} // namespace pic18
