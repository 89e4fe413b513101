#include "CostModel.h"

#include "Patterns.h"
#include "Runtime.h"
#include "Widths.h"

#include "llvm/Analysis/ValueTracking.h"
#include "llvm/IR/Constants.h"
#include "llvm/IR/DataLayout.h"
#include "llvm/IR/GetElementPtrTypeIterator.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/IntrinsicInst.h"
#include "llvm/Support/Format.h"
#include "llvm/Support/MathExtras.h"
#include "llvm/Support/raw_ostream.h"

using namespace llvm;

namespace pic18 {
namespace {

constexpr char GlueKind[] = "pic18.glue";

unsigned scalarBits(Type *Ty) {
    Ty = Ty->getScalarType();
    if (Ty->isPointerTy())
        return 16;
    if (Ty->isFloatingPointTy())
        return 32;
    return Ty->isIntegerTy() ? Ty->getIntegerBitWidth() : 8;
}

uint64_t lanes(Type *Ty) {
    if (auto *V = dyn_cast<FixedVectorType>(Ty))
        return V->getNumElements();
    return 1;
}

uint64_t constantArg(const CallBase &Call, unsigned Index) {
    auto *C = dyn_cast<ConstantInt>(Call.getArgOperand(Index));
    return C ? C->getZExtValue() : 0;
}

// Where a load or store goes, which decides its instructions: access-bank
// MOVF/MOVWF, TBLRD for const data (XC8 keeps it in program memory), or an
// FSR for anything reached through a pointer or a variable index.
// A pointer variable (a phi, an argument, a loaded pointer) is another
// matter than an object indexed by a variable: SDCC makes it a 3-byte generic
// pointer and calls a library routine for each access.
enum class Memory { Rom, Global, Local, Indexed, Pointer };

Memory classify(const Value *Ptr, const DataLayout &DL) {
    APInt Offset(DL.getIndexTypeSizeInBits(Ptr->getType()), 0);
    const Value *Base = Ptr->stripAndAccumulateConstantOffsets(DL, Offset, true);
    if (auto *GV = dyn_cast<GlobalVariable>(Base))
        return GV->isConstant() ? Memory::Rom : Memory::Global;
    if (isa<AllocaInst>(Base))
        return Memory::Local;
    const Value *Object = getUnderlyingObject(Ptr);
    if (auto *GV = dyn_cast<GlobalVariable>(Object); GV && GV->isConstant())
        return Memory::Rom;
    return isa<GlobalVariable>(Object) || isa<AllocaInst>(Object) ? Memory::Indexed : Memory::Pointer;
}

} // namespace

void markGlue(Instruction &I) { I.setMetadata(GlueKind, MDNode::get(I.getContext(), {})); }

uint64_t picBytes(Type *Ty) {
    if (auto *S = dyn_cast<StructType>(Ty)) {
        uint64_t Sum = 0;
        for (Type *Element : S->elements())
            Sum += picBytes(Element);
        return Sum;
    }
    if (auto *A = dyn_cast<ArrayType>(Ty))
        return A->getNumElements() * picBytes(A->getElementType());
    if (!Ty->isIntOrIntVectorTy() && !Ty->isPtrOrPtrVectorTy() && !Ty->isFPOrFPVectorTy())
        return 0;
    return lanes(Ty) * ((scalarBits(Ty) + 7) / 8);
}

uint64_t CostModel::width(StringRef Op, Type *Ty, Growth G) const {
    return lanes(Ty) * Table.byWidth(Op, scalarBits(Ty), G);
}

// An integer operation at the width a PIC18 compiler would compute it.
uint64_t CostModel::width(StringRef Op, const Instruction &I, Growth G) const {
    return lanes(I.getType()) * Table.byWidth(Op, resultBits(I), G);
}

// A compare computes at its operands' width, not its i1 result's.
unsigned CostModel::resultBits(const Instruction &I) const {
    Type *Ty = isa<ICmpInst>(I) ? I.getOperand(0)->getType() : I.getType();
    unsigned Bits = scalarBits(Ty);
    if (!Narrow || !Ty->isIntOrIntVectorTy())
        return Bits;
    return std::min(Bits, Narrow->ofResult(I));
}

unsigned CostModel::operandBits(const Value &V) const {
    unsigned Bits = scalarBits(V.getType());
    if (!Narrow || !V.getType()->isIntOrIntVectorTy())
        return Bits;
    return std::min(Bits, Narrow->ofOperand(V));
}

static uint64_t bytesOf(unsigned Bits) { return (Bits + 7) / 8; }

Cost CostModel::of(const Instruction &I) const {
    if (I.hasMetadata(GlueKind))
        return {};
    if (auto *Call = dyn_cast<CallBase>(&I))
        return call(*Call);
    return {plain(I)};
}

uint64_t CostModel::plain(const Instruction &I) const {
    Type *Ty = I.getType();
    switch (I.getOpcode()) {
    case Instruction::Add:
    case Instruction::Sub: return add(I);
    case Instruction::And:
    case Instruction::Or:
    case Instruction::Xor: return logic(cast<BinaryOperator>(I));
    case Instruction::Shl:
    case Instruction::LShr:
    case Instruction::AShr: return shift(cast<BinaryOperator>(I));
    case Instruction::Mul: return width("mul", I, Growth::Quadratic);
    case Instruction::UDiv:
    case Instruction::SDiv: return width("div", I, Growth::Quadratic);
    case Instruction::URem:
    case Instruction::SRem: return width("rem", I, Growth::Quadratic);
    case Instruction::FAdd:
    case Instruction::FSub: return lanes(Ty) * get("float.add");
    case Instruction::FMul: return lanes(Ty) * get("float.mul");
    case Instruction::FDiv:
    case Instruction::FRem: return lanes(Ty) * get("float.div");
    case Instruction::FNeg: return lanes(Ty) * get("float.neg");
    case Instruction::FCmp: return lanes(I.getOperand(0)->getType()) * get("float.cmp");
    case Instruction::ICmp: return compare(I);
    case Instruction::FPToSI:
    case Instruction::FPToUI: return lanes(Ty) * get("float.ftoi");
    case Instruction::SIToFP:
    case Instruction::UIToFP: return lanes(Ty) * get("float.itof");
    case Instruction::ZExt: return extend(I, "ext.zero");
    case Instruction::SExt: return extend(I, "ext.sign");
    case Instruction::Select: return get("br.cond") + selectBytes(I) * get("move.byte");
    case Instruction::GetElementPtr: return gep(I);
    case Instruction::Load: return ramRead(I);
    case Instruction::Store: return ramWrite(I);
    case Instruction::Br: return branch(I);
    case Instruction::Switch: return switchCost(I);
    case Instruction::IndirectBr: return get("br");
    case Instruction::Ret: return ret(I);
    case Instruction::PHI: return loopCarried(cast<PHINode>(I));
    default: return 0; // casts, allocas, aggregates: no PIC18 code of their own
    }
}

uint64_t CostModel::logic(const BinaryOperator &Op) const {
    if (isBitTest(Op) || singleBitUpdate(Op))
        return 0; // part of a BTFSx or of a BSF/BCF/BTG
    return width("logic", Op);
}

// The first read of a BSF/BCF/BTG carries the whole instruction; its other
// reads, ops and write are free.
Optional<uint64_t> CostModel::bitUpdate(const Instruction &I) const {
    const Instruction *Write = singleBitUpdate(I);
    if (!Write)
        return None;
    if (firstRead(*Write) != &I)
        return 0;
    return isFieldToggle(*Write) ? get("bit.field.toggle") : get("bit.rmw");
}

// A constant shift is unrolled: whole bytes move (shift.byte each), the rest
// shifts one bit position at a time, or from 3 positions on by a nibble swap
// (shift.nibble) and the positions left; a variable shift loops over about
// half the width.
uint64_t CostModel::shift(const BinaryOperator &Op) const {
    Type *Ty = Op.getType();
    unsigned Bits = resultBits(Op);
    if (auto *Amount = dyn_cast<ConstantInt>(Op.getOperand(1))) {
        uint64_t N = std::min<uint64_t>(Amount->getZExtValue(), scalarBits(Ty));
        uint64_t P = N % 8, Step = Table.byWidth("shift", Bits), Positions = Step * P;
        if (P >= 3) // SWAPF and a mask shift by 4; a rotate more or less for 3, 5, 6, 7
            Positions = std::min(Positions, Table.byWidth("shift.nibble", Bits) + Step * (P > 4 ? P - 4 : 4 - P));
        uint64_t Moves = N >= 8 ? bytesOf(Bits) * get("shift.byte") : 0;
        return lanes(Ty) * (Positions + Moves);
    }
    return lanes(Ty) * Table.byWidth("shift.var", Bits) * (Bits / 2);
}

uint64_t CostModel::compare(const Instruction &I) const {
    const auto &Cmp = cast<ICmpInst>(I);
    if (auto *And = dyn_cast<BinaryOperator>(Cmp.getOperand(0)); And && isBitTest(*And))
        return isBitTestOfRead(*And) ? 0 : get("bit.test");
    Type *Ty = Cmp.getOperand(0)->getType();
    unsigned Bits = resultBits(Cmp);
    uint64_t Lanes = lanes(Ty);
    auto *Rhs = dyn_cast<Constant>(Cmp.getOperand(1));
    if (Cmp.isEquality() && Rhs && Rhs->isNullValue())
        return Lanes * Table.byWidth("cmp.zero", Bits);
    return Lanes * Table.byWidth("cmp", Bits);
}

// A value carried around a loop: SDCC keeps it in one pseudo-register and
// computes its next value in another, copying between them each iteration
// (phi.byte per byte; XC8 updates in place, 0). Other phis are free.
uint64_t CostModel::loopCarried(const PHINode &Phi) const {
    if (!Narrow || !Narrow->isLoopHeader(*Phi.getParent()) || !Phi.getType()->isIntegerTy())
        return 0;
    return bytesOf(resultBits(Phi)) * get("phi.byte");
}

// The bytes below a constant's lowest non-zero byte pass through unchanged
// (x += 256 is one ADDWF on the high byte).
uint64_t CostModel::add(const Instruction &I) const {
    unsigned Bits = resultBits(I);
    uint64_t Bytes = bytesOf(Bits), Skipped = 0;
    if (auto *C = dyn_cast<ConstantInt>(I.getOperand(1)); C && !C->isZero())
        Skipped = std::min<uint64_t>(C->getValue().countTrailingZeros() / 8, Bytes - 1);
    if (Skipped == 0)
        return lanes(I.getType()) * Table.byWidth("add", Bits);
    return lanes(I.getType()) * (Bytes - Skipped) * Table.byWidth("add", 8);
}

// Only the added bytes that some user computes with are materialised
// (CLRF/SETF); a source computed narrower than its type has fewer bytes of
// its own.
uint64_t CostModel::extend(const Instruction &I, StringRef Key) const {
    const Value *Source = I.getOperand(0);
    unsigned FromBits = scalarBits(Source->getType());
    if (auto *Op = dyn_cast<BinaryOperator>(Source))
        FromBits = resultBits(*Op);
    unsigned Used = 0;
    for (const User *U : I.users()) {
        auto *Op = dyn_cast<Instruction>(U);
        bool Computes = Op && (isa<BinaryOperator>(Op) || isa<ICmpInst>(Op) || isa<SelectInst>(Op));
        Used = std::max(Used, Computes ? resultBits(*Op) : resultBits(I));
    }
    uint64_t Lanes = lanes(I.getType());
    uint64_t From = bytesOf(FromBits), To = bytesOf(std::min(Used, resultBits(I)));
    return To > From ? Lanes * (To - From) * get(Key) : 0;
}

uint64_t CostModel::selectBytes(const Instruction &I) const {
    Type *Ty = I.getType();
    return Ty->isIntOrIntVectorTy() ? lanes(Ty) * bytesOf(resultBits(I)) : picBytes(Ty);
}

// Constant indices fold into the address; each variable one is a 16-bit add
// of the index scaled by the element size.
uint64_t CostModel::gep(const Instruction &I) const {
    const auto &GEP = cast<GetElementPtrInst>(I);
    uint64_t Sum = 0;
    for (gep_type_iterator It = gep_type_begin(GEP), End = gep_type_end(GEP); It != End; ++It) {
        if (isa<Constant>(It.getOperand()))
            continue;
        uint64_t Size = DL.getTypeAllocSize(It.getIndexedType()).getFixedSize();
        uint64_t Scale = Size <= 1             ? 0
                         : isPowerOf2_64(Size) ? Table.byWidth("shift", 16) * Log2_64(Size)
                                               : Table.byWidth("mul", 16);
        Sum += Table.byWidth("add", 16) + Scale;
    }
    return Sum;
}

// An unconditional branch to the next block in layout is a fall-through.
uint64_t CostModel::branch(const Instruction &I) const {
    const auto &Br = cast<BranchInst>(I);
    if (Br.isConditional())
        return get("br.cond");
    return Br.getSuccessor(0) == I.getParent()->getNextNode() ? 0 : get("br");
}

// A jump table where SDCC's pic16 port builds one (SDCCicode.c
// geniCodeJumpTable with its port costs: at most 85 entries, 4 bytes per
// case of a compare chain against 3 per table entry + 3) and the profile's
// compiler would (switch.table.cases: the fewest cases it dispatches through
// a table), else a compare chain, which on average tests half the cases
// before the match.
uint64_t CostModel::switchCost(const Instruction &I) const {
    const auto &SI = cast<SwitchInst>(I);
    uint64_t Cases = SI.getNumCases();
    uint64_t Bytes = bytesOf(operandBits(*SI.getCondition()));
    if (Cases > 0 && SI.getCondition()->getType()->getIntegerBitWidth() <= 64) {
        APInt Min = SI.case_begin()->getCaseValue()->getValue(), Max = Min;
        for (const auto &Case : SI.cases()) {
            Min = APIntOps::smin(Min, Case.getCaseValue()->getValue());
            Max = APIntOps::smax(Max, Case.getCaseValue()->getValue());
        }
        uint64_t Span = (Max - Min).getLimitedValue(UINT32_MAX) + 1;
        if (Cases >= get("switch.table.cases") && Span <= 85 && 4 * Cases >= 3 * Span + 3)
            return get("switch.table");
    }
    return get("switch.base") + divideCeil(get("switch.case") * Bytes * (Cases ? Cases - 1 : 0), 2);
}

// RETURN itself is in "call"; interrupts end with their epilogue (RETFIE).
uint64_t CostModel::ret(const Instruction &I) const {
    StringRef Name = I.getFunction()->getName();
    if (Name == names::IsrHigh)
        return get("isr.high.epilogue");
    if (Name == names::IsrLow)
        return get("isr.low.epilogue");
    if (Name == names::Main)
        return 0;
    Type *Ty = I.getFunction()->getReturnType();
    return Ty->isVoidTy() ? 0 : picBytes(Ty) * get("ret.byte");
}

uint64_t CostModel::ramRead(const Instruction &I) const {
    if (Optional<uint64_t> Bit = bitUpdate(I))
        return *Bit;
    const auto &L = cast<LoadInst>(I);
    uint64_t Bytes = picBytes(L.getType());
    switch (classify(L.getPointerOperand(), DL)) {
    case Memory::Rom: return Bytes * get("load.rom");
    case Memory::Global: return Bytes * get("load.global") + get("bank.select");
    case Memory::Local: return Bytes * get("load.local");
    case Memory::Indexed: return Bytes * get("load.ptr") + get("ptr.setup");
    case Memory::Pointer: return Bytes * get("load.ptr") + get("ptr.setup") + get("ptr.generic");
    }
    llvm_unreachable("memory class");
}

uint64_t CostModel::ramWrite(const Instruction &I) const {
    const auto &S = cast<StoreInst>(I);
    if (singleBitUpdate(I))
        return 0; // BSF f,b
    if (inPlaceUpdate(I))
        return picBytes(S.getValueOperand()->getType()) * get("inplace.write"); // ADDWF f,F
    const Value *V = S.getValueOperand();
    switch (classify(S.getPointerOperand(), DL)) {
    case Memory::Rom:
    case Memory::Global: return storedBytes(V, get("store.global")) + get("bank.select");
    case Memory::Local: return storedBytes(V, get("store.local"));
    case Memory::Indexed: return storedBytes(V, get("store.ptr")) + get("ptr.setup");
    case Memory::Pointer: return storedBytes(V, get("store.ptr")) + get("ptr.setup") + get("ptr.generic");
    }
    llvm_unreachable("memory class");
}

// A zero byte is one CLRF; any other constant byte needs a MOVLW first.
uint64_t CostModel::storedBytes(const Value *V, uint64_t StoreCost) const {
    uint64_t Bytes = picBytes(V->getType());
    auto *C = dyn_cast<Constant>(V);
    if (!C)
        return Bytes * StoreCost;
    uint64_t Zero = 0;
    if (auto *CI = dyn_cast<ConstantInt>(C)) {
        APInt Value = CI->getValue().zextOrTrunc(Bytes * 8);
        for (uint64_t B = 0; B < Bytes; ++B)
            Zero += Value.extractBitsAsZExtValue(8, B * 8) == 0;
    } else if (C->isNullValue()) {
        Zero = Bytes;
    }
    return Zero * get("store.zero") + (Bytes - Zero) * (StoreCost + get("imm.byte"));
}

uint64_t CostModel::sfrRead(const CallBase &Call) const {
    if (Optional<uint64_t> Bit = bitUpdate(Call))
        return *Bit;
    uint64_t Indirect = isa<ConstantInt>(Call.getArgOperand(0)) ? 0 : get("ptr.setup");
    return get("sfr.read") + Indirect;
}

uint64_t CostModel::sfrWrite(const CallBase &Call) const {
    if (singleBitUpdate(Call))
        return 0;
    if (inPlaceUpdate(Call))
        return get("inplace.write");
    uint64_t Indirect = isa<ConstantInt>(Call.getArgOperand(0)) ? 0 : get("ptr.setup");
    return storedBytes(Call.getArgOperand(1), get("sfr.write")) + Indirect;
}

Cost CostModel::call(const CallBase &Call) const {
    switch (classifyCall(Call)) {
    case CallKind::SfrRead: return {sfrRead(Call)};
    case CallKind::SfrWrite: return {sfrWrite(Call)};
    case CallKind::DynLoad: return {constantArg(Call, 1) * get("load.ptr") + get("ptr.setup")};
    case CallKind::DynStore: return {constantArg(Call, 2) * get("store.ptr") + get("ptr.setup")};
    case CallKind::Nop:
    case CallKind::Clrwdt: return {1};
    case CallKind::Delay:
        if (isa<ConstantInt>(Call.getArgOperand(0)))
            return {constantArg(Call, 0)};
        return {0, Call.getArgOperand(0), 1};
    case CallKind::Runtime: return {};
    case CallKind::Intrinsic: return intrinsic(cast<IntrinsicInst>(Call));
    case CallKind::Other: return {otherCall(Call)};
    }
    llvm_unreachable("call kind");
}

// Setup + Length * PerByte, at run time when the length is not a constant.
static Cost bulk(Value *Length, uint64_t Setup, uint64_t PerByte) {
    if (auto *C = dyn_cast<ConstantInt>(Length))
        return {Setup + C->getZExtValue() * PerByte};
    return {Setup, Length, PerByte};
}

Cost CostModel::intrinsic(const IntrinsicInst &II) const {
    Type *Ty = II.getType();
    switch (II.getIntrinsicID()) {
    case Intrinsic::memcpy:
    case Intrinsic::memcpy_inline:
    case Intrinsic::memmove: return bulk(II.getArgOperand(2), 2 * get("ptr.setup"), get("mem.copy.byte"));
    case Intrinsic::memset: return bulk(II.getArgOperand(2), get("ptr.setup"), get("mem.set.byte"));
    case Intrinsic::smax:
    case Intrinsic::smin:
    case Intrinsic::umax:
    case Intrinsic::umin: return {width("cmp", II) + get("br.cond") + selectBytes(II) * get("move.byte")};
    case Intrinsic::abs: return {width("cmp", II) + get("br.cond") + width("add", II)};
    case Intrinsic::fmuladd:
    case Intrinsic::fma: return {lanes(Ty) * (get("float.mul") + get("float.add"))};
    case Intrinsic::sadd_with_overflow:
    case Intrinsic::uadd_with_overflow:
    case Intrinsic::ssub_with_overflow:
    case Intrinsic::usub_with_overflow: return {width("add", II.getArgOperand(0)->getType())};
    case Intrinsic::smul_with_overflow:
    case Intrinsic::umul_with_overflow: return {width("mul", II.getArgOperand(0)->getType(), Growth::Quadratic)};
    default: break;
    }
    if (II.isAssumeLikeIntrinsic())
        return {}; // debug info, lifetimes, assumptions: no code
    // llvm.sqrt.f32 and friends are the math library's sqrtf...
    StringRef Base = II.getCalledFunction()->getName().drop_front(5).split('.').first;
    std::string Name = (Base + (Ty->getScalarType()->isFloatTy() ? "f" : "")).str();
    if (Optional<uint64_t> Lib = library(Name))
        return {*Lib};
    return {otherCall(II)}; // ...anything else is costed as a library routine
}

// "lib.NAME"; a double function falls back to its float twin, as PIC18
// compilers give double the float format.
Optional<uint64_t> CostModel::library(StringRef Name) const {
    if (Optional<uint64_t> Cost = Table.lookup(("lib." + Name).str()))
        return Cost;
    if (Name.endswith("f"))
        return None;
    return Table.lookup(("lib." + Name + "f").str());
}

Optional<uint64_t> CostModel::overrideOf(const Function &F) const {
    return Table.lookup(("function." + F.getName()).str());
}

uint64_t CostModel::otherCall(const CallBase &Call) const {
    if (const Function *F = Call.getCalledFunction()) {
        if (Optional<uint64_t> N = overrideOf(*F))
            return *N;
        if (Optional<uint64_t> N = library(F->getName()))
            return *N;
    }
    uint64_t ArgBytes = 0;
    for (const Use &Arg : Call.args())
        ArgBytes += picBytes(Arg->getType());
    uint64_t Cycles = get("call") + ArgBytes * get("call.arg.byte");
    return Call.isIndirectCall() ? Cycles + get("call.indirect") : Cycles;
}

uint64_t CostModel::entryCost(const Function &F) const {
    if (F.getName() == names::IsrHigh)
        return get("isr.high.prologue");
    if (F.getName() == names::IsrLow)
        return get("isr.low.prologue");
    return 0;
}

// Library routines are leaf code that touches no SFR; everything else
// (firmware in this or another file, indirect calls) may.
bool CostModel::isFirmwareCall(const CallBase &Call) const {
    if (classifyCall(Call) != CallKind::Other)
        return false;
    const Function *F = Call.getCalledFunction();
    return !F || overrideOf(*F) || !library(F->getName());
}

bool CostModel::endsSegment(const Instruction &I) const {
    auto *Call = dyn_cast<CallBase>(&I);
    if (!Call)
        return false;
    switch (classifyCall(*Call)) {
    case CallKind::SfrRead:
    case CallKind::SfrWrite:
    case CallKind::DynLoad:
    case CallKind::DynStore: return true;
    default: return isFirmwareCall(*Call);
    }
}

void explainCosts(const Function &F, const CostModel &Costs, raw_ostream &OS) {
    OS << "pic18 costs: " << F.getName() << "\n";
    for (const BasicBlock &BB : F) {
        OS << "  " << (BB.hasName() ? BB.getName() : "<block>") << ":\n";
        for (const Instruction &I : BB) {
            Cost C = Costs.of(I);
            OS << "  " << format("%6llu", (unsigned long long)C.Fixed) << (C.Count ? "+n" : "  ") << I << "\n";
        }
    }
}

} // namespace pic18
