#include "SfrLowering.h"

#include "CostModel.h"
#include "Diagnostics.h"

#include "pic18_abi.h"

#include "llvm/Analysis/ValueTracking.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/InstIterator.h"
#include "llvm/IR/IntrinsicInst.h"
#include "llvm/Support/Format.h"

using namespace llvm;

namespace pic18 {
namespace {

// Builds the byte-splitting code around the runtime calls; everything but the
// calls is glue that the cost model does not charge.
class GlueBuilder : public IRBuilder<ConstantFolder, IRBuilderCallbackInserter> {
public:
    explicit GlueBuilder(Instruction &Before)
        : IRBuilder(Before.getContext(), ConstantFolder(), IRBuilderCallbackInserter(mark)) {
        SetInsertPoint(&Before);
    }

private:
    static void mark(Instruction *I) {
        if (!isa<CallBase>(I))
            markGlue(*I);
    }
};

std::string typeName(Type *Ty) {
    std::string Name;
    raw_string_ostream(Name) << *Ty;
    return Name;
}

std::string hex(int64_t Address) {
    std::string Text;
    raw_string_ostream(Text) << format("0x%03llX", static_cast<long long>(Address));
    return Text;
}

} // namespace

void SfrLowering::run(Function &F) {
    SmallVector<Instruction *, 32> Work;
    for (Instruction &I : instructions(F))
        if (isa<LoadInst, StoreInst, AtomicRMWInst, AtomicCmpXchgInst, MemIntrinsic>(I))
            Work.push_back(&I);
    for (Instruction *I : Work)
        visit(*I);
}

// All underlying objects in SFR space, or all of them ordinary RAM objects;
// anything else (arguments, loaded pointers, inttoptr, mixtures) is unknown.
SfrLowering::Space SfrLowering::spaceOf(const Value *Ptr) const {
    SmallVector<const Value *, 4> Objects;
    getUnderlyingObjects(Ptr, Objects);
    bool AllSfr = true, AllRam = true;
    for (const Value *Object : Objects) {
        bool IsSfr = Object == Rt.sfrArray();
        AllSfr &= IsSfr;
        AllRam &= !IsSfr && (isa<AllocaInst>(Object) || isa<GlobalVariable>(Object));
    }
    return AllSfr ? Space::Sfr : AllRam ? Space::Ram : Space::Unknown;
}

bool SfrLowering::constantAddress(const Value *Ptr, int64_t &Address) const {
    const DataLayout &DL = Rt.sfrArray()->getParent()->getDataLayout();
    APInt Offset(DL.getIndexTypeSizeInBits(Ptr->getType()), 0);
    if (Ptr->stripAndAccumulateConstantOffsets(DL, Offset, true) != Rt.sfrArray())
        return false;
    Address = Offset.getSExtValue();
    return true;
}

void SfrLowering::visit(Instruction &I) {
    Value *Ptr = getLoadStorePointerOperand(&I);
    if (!Ptr) { // atomics and memory intrinsics: never valid on SFRs
        for (Value *Operand : I.operands())
            if (Operand->getType()->isPointerTy() && spaceOf(Operand) == Space::Sfr)
                return reportSfrMisuse(I, Operand);
        return;
    }
    Type *Ty = getLoadStoreType(&I);
    bool Atomic = isa<LoadInst>(I) ? cast<LoadInst>(I).isAtomic() : cast<StoreInst>(I).isAtomic();
    bool Volatile = isa<LoadInst>(I) ? cast<LoadInst>(I).isVolatile() : cast<StoreInst>(I).isVolatile();
    switch (spaceOf(Ptr)) {
    case Space::Sfr: return Atomic ? reportSfrMisuse(I, Ptr) : lowerSfrAccess(I, Ptr, Ty);
    case Space::Unknown:
        if (Volatile && !Atomic)
            lowerDynAccess(I, Ptr, Ty);
        return;
    case Space::Ram: return;
    }
}

void SfrLowering::reportSfrMisuse(Instruction &I, Value *Ptr) {
    int64_t Address;
    std::string Where = constantAddress(Ptr, Address) ? "SFR " + hex(Address) : std::string("SFR space");
    if (isa<MemIntrinsic>(I))
        return reportError(I, "block copy or fill (memcpy/memset) of " + Where, "copy SFRs one register at a time");
    reportError(I, "atomic access to " + Where, "SFR accesses are plain byte reads and writes");
}

bool SfrLowering::checkSfrAccess(Instruction &I, Value *Ptr, Type *Ty) {
    int64_t Address = 0;
    bool Constant = constantAddress(Ptr, Address);
    std::string Where = Constant ? "SFR " + hex(Address) : std::string("SFR space");
    if (!Ty->isIntegerTy()) {
        reportError(I, "access of type '" + typeName(Ty) + "' to " + Where, "SFRs are 8-bit integer registers");
        return false;
    }
    unsigned Bits = Ty->getIntegerBitWidth();
    if (Bits % 8 || Bits > 32) {
        reportError(I, Twine(Bits) + "-bit access to " + Where, "the PIC18 has 8-bit registers");
        return false;
    }
    if (Constant && Address < int64_t(PIC18_SFR_FIRST)) {
        reportError(I, "access to " + hex(Address) + " through " + names::SfrArray,
                    "that is below SFR space (0xF00); keep RAM data in ordinary C variables");
        return false;
    }
    if (Constant && Address + Bits / 8 > int64_t(PIC18_DATA_SIZE)) {
        reportError(I, Twine(Bits) + "-bit access to " + Where, "it runs past the end of SFR space (0xFFF)");
        return false;
    }
    return true;
}

// The 16-bit SFR address: a constant, or computed from the pointer.
Value *SfrLowering::sfrAddress(Instruction &I, Value *Ptr) {
    int64_t Address;
    GlueBuilder B(I);
    if (constantAddress(Ptr, Address))
        return B.getInt16(Address);
    Value *Offset = B.CreateSub(B.CreatePtrToInt(Ptr, B.getInt64Ty()), B.CreatePtrToInt(Rt.sfrArray(), B.getInt64Ty()));
    return B.CreateTrunc(Offset, B.getInt16Ty());
}

void SfrLowering::lowerSfrAccess(Instruction &I, Value *Ptr, Type *Ty) {
    if (!checkSfrAccess(I, Ptr, Ty))
        return;
    Value *Address = sfrAddress(I, Ptr);
    GlueBuilder B(I);
    auto byteAddress = [&](unsigned N) { return N ? B.CreateAdd(Address, B.getInt16(N)) : Address; };
    unsigned Bytes = Ty->getIntegerBitWidth() / 8;
    if (isa<LoadInst>(I)) {
        Value *Result = nullptr;
        for (unsigned N = 0; N < Bytes; ++N) { // low byte first
            Value *Byte = B.CreateZExt(B.CreateCall(Rt.sfrRead(), {byteAddress(N)}), Ty);
            if (N)
                Byte = B.CreateShl(Byte, 8 * N);
            Result = Result ? B.CreateOr(Result, Byte) : Byte;
        }
        I.replaceAllUsesWith(Result);
    } else {
        Value *V = cast<StoreInst>(I).getValueOperand();
        for (unsigned N = Bytes; N-- > 0;) { // high byte first
            Value *Byte = N ? B.CreateLShr(V, 8 * N) : V;
            B.CreateCall(Rt.sfrWrite(), {byteAddress(N), B.CreateTrunc(Byte, B.getInt8Ty())});
        }
    }
    I.eraseFromParent();
}

void SfrLowering::lowerDynAccess(Instruction &I, Value *Ptr, Type *Ty) {
    const DataLayout &DL = I.getModule()->getDataLayout();
    uint64_t Size = DL.getTypeStoreSize(Ty);
    bool Scalar = (Ty->isIntegerTy() && Ty->getIntegerBitWidth() == Size * 8) || Ty->isPointerTy() || Ty->isFloatTy() ||
                  Ty->isDoubleTy();
    if (!Scalar || !(Size == 1 || Size == 2 || Size == 4 || Size == 8)) {
        return reportError(I, "volatile access of type '" + typeName(Ty) + "' through a pointer",
                           "only 1, 2, 4 and 8-byte integers, pointers, float and double are supported");
    }
    GlueBuilder B(I);
    Value *Raw = B.CreatePointerCast(Ptr, B.getInt8PtrTy());
    IntegerType *Bits = B.getIntNTy(Size * 8);
    if (isa<LoadInst>(I)) {
        Value *Loaded = B.CreateTrunc(B.CreateCall(Rt.dynLoad(), {Raw, B.getInt32(Size)}), Bits);
        I.replaceAllUsesWith(Ty->isPointerTy() ? B.CreateIntToPtr(Loaded, Ty) : B.CreateBitCast(Loaded, Ty));
    } else {
        Value *V = cast<StoreInst>(I).getValueOperand();
        Value *Raw64 =
            B.CreateZExt(Ty->isPointerTy() ? B.CreatePtrToInt(V, Bits) : B.CreateBitCast(V, Bits), B.getInt64Ty());
        B.CreateCall(Rt.dynStore(), {Raw, Raw64, B.getInt32(Size)});
    }
    I.eraseFromParent();
}

} // namespace pic18
