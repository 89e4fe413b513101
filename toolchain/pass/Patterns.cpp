#include "Patterns.h"

#include "Runtime.h"

#include "llvm/ADT/Optional.h"
#include "llvm/ADT/SmallVector.h"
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

namespace {

// The value a byte expression of a self-update yields when every read of the
// location returns X; None if it is not such an expression.
Optional<uint8_t> evaluate(const Value *V, const Value *Location, const BasicBlock *BB, uint8_t X,
                           SmallVectorImpl<const Instruction *> *Reads) {
    if (auto *C = dyn_cast<ConstantInt>(V))
        return uint8_t(C->getZExtValue());
    auto *I = dyn_cast<Instruction>(V);
    if (!I || !I->getType()->isIntegerTy(8) || !I->hasOneUse() || I->getParent() != BB)
        return None;
    if (isRead(I, Location)) {
        if (Reads)
            Reads->push_back(I);
        return X;
    }
    auto *Op = dyn_cast<BinaryOperator>(I);
    if (!Op)
        return None;
    Optional<uint8_t> A = evaluate(Op->getOperand(0), Location, BB, X, Reads);
    Optional<uint8_t> B = A ? evaluate(Op->getOperand(1), Location, BB, X, Reads) : None;
    if (!B)
        return None;
    switch (Op->getOpcode()) {
    case Instruction::And: return uint8_t(*A & *B);
    case Instruction::Or: return uint8_t(*A | *B);
    case Instruction::Xor: return uint8_t(*A ^ *B);
    case Instruction::Shl: return *B < 8 ? Optional<uint8_t>(uint8_t(*A << *B)) : None;
    case Instruction::LShr: return *B < 8 ? Optional<uint8_t>(uint8_t(*A >> *B)) : None;
    default: return None;
    }
}

// The update as a function of the old byte, for all 256 values.
bool updateTable(const Instruction &Write, uint8_t (&F)[256]) {
    Access A;
    if (!asAccess(Write, A) || !A.Stored || !A.Stored->getType()->isIntegerTy(8))
        return false;
    SmallVector<const Instruction *, 2> Reads;
    for (unsigned X = 0; X < 256; ++X) {
        Optional<uint8_t> Y = evaluate(A.Stored, A.Location, Write.getParent(), X, X ? nullptr : &Reads);
        if (!Y || Reads.empty())
            return false;
        F[X] = *Y;
    }
    return true;
}

enum class BitWrite { None, Set, Clear, Toggle };

BitWrite classifyBitWrite(const Instruction &Write) {
    uint8_t F[256];
    if (!updateTable(Write, F))
        return BitWrite::None;
    auto all = [&](auto Expected) {
        for (unsigned X = 0; X < 256; ++X)
            if (F[X] != uint8_t(Expected(X)))
                return false;
        return true;
    };
    uint8_t Set = F[0], Clear = uint8_t(~F[255]), Toggle = F[0];
    if (isPowerOf2_32(Set) && all([&](unsigned X) { return X | Set; }))
        return BitWrite::Set;
    if (isPowerOf2_32(Clear) && all([&](unsigned X) { return X & ~Clear; }))
        return BitWrite::Clear;
    if (isPowerOf2_32(Toggle) && all([&](unsigned X) { return X ^ Toggle; }))
        return BitWrite::Toggle;
    return BitWrite::None;
}

bool isSingleBitWrite(const Instruction &Write) { return classifyBitWrite(Write) != BitWrite::None; }

// Follows single uses up to the write they feed, in the same block.
const Instruction *fedWrite(const Instruction &I) {
    const Instruction *Cur = &I;
    for (unsigned Depth = 0; Depth < 16 && Cur->hasOneUse(); ++Depth) {
        auto *User = cast<Instruction>(Cur->user_back());
        Access A;
        if (User->getParent() != I.getParent())
            return nullptr;
        if (asAccess(*User, A) && A.Stored == Cur)
            return User;
        Cur = User;
    }
    return nullptr;
}

} // namespace

const Instruction *singleBitUpdate(const Instruction &I) {
    Access A;
    const Instruction *Write = asAccess(I, A) && A.Stored ? &I : fedWrite(I);
    return Write && isSingleBitWrite(*Write) ? Write : nullptr;
}

const Instruction *firstRead(const Instruction &Write) {
    Access A;
    asAccess(Write, A);
    SmallVector<const Instruction *, 2> Reads;
    evaluate(A.Stored, A.Location, Write.getParent(), 0, &Reads);
    const Instruction *First = Reads.front();
    for (const Instruction *Read : Reads)
        if (Read->comesBefore(First))
            First = Read;
    return First;
}

bool isFieldToggle(const Instruction &Write) {
    Access A;
    if (!asAccess(Write, A) || !A.Stored || classifyBitWrite(Write) != BitWrite::Toggle)
        return false;
    auto *Op = dyn_cast<BinaryOperator>(A.Stored);
    return !(Op && Op->getOpcode() == Instruction::Xor && isRead(Op->getOperand(0), A.Location) &&
             isa<ConstantInt>(Op->getOperand(1)));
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
