#include "EntryPoints.h"

#include "Diagnostics.h"
#include "Runtime.h"

#include "pic18_abi.h"

#include "llvm/IR/Constants.h"
#include "llvm/IR/GlobalVariable.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Module.h"

using namespace llvm;

namespace pic18 {
namespace {

constexpr char InterruptPrefix[] = "pic18.interrupt.";

struct Interrupts {
    Function *High = nullptr;
    Function *Low = nullptr;
};

// The string of an llvm.global.annotations entry, e.g. "pic18.interrupt.".
StringRef annotationText(const Constant *Entry) {
    auto *GV = dyn_cast<GlobalVariable>(Entry->getOperand(1)->stripPointerCasts());
    auto *Data = GV && GV->hasInitializer() ? dyn_cast<ConstantDataArray>(GV->getInitializer()) : nullptr;
    return Data && Data->isCString() ? Data->getAsCString() : StringRef();
}

// __interrupt() and __interrupt(high_priority) are high priority.
Function **slotFor(Interrupts &Found, Function &F, StringRef Priority) {
    if (Priority.empty() || Priority == "high_priority")
        return &Found.High;
    if (Priority == "low_priority")
        return &Found.Low;
    reportError(F, "unknown interrupt priority '" + Priority + "'", "use high_priority or low_priority");
    return nullptr;
}

void addInterrupt(Interrupts &Found, Function &F, StringRef Priority) {
    if (!F.getReturnType()->isVoidTy() || !F.arg_empty())
        return reportError(F, "interrupt function with parameters or a return value", "an ISR must be 'void f(void)'");
    Function **Slot = slotFor(Found, F, Priority);
    if (!Slot || *Slot == &F)
        return;
    if (*Slot) {
        return reportError(F, Twine("a second ") + (Slot == &Found.High ? "high" : "low") + "-priority interrupt",
                           "the PIC18 has one vector per priority; " + (*Slot)->getName() + " is already one");
    }
    *Slot = &F;
}

Interrupts findInterrupts(Module &M) {
    Interrupts Found;
    GlobalVariable *Annotations = M.getNamedGlobal("llvm.global.annotations");
    auto *Entries = Annotations ? dyn_cast<ConstantArray>(Annotations->getInitializer()) : nullptr;
    if (!Entries)
        return Found;
    for (const Use &U : Entries->operands()) {
        auto *Entry = cast<Constant>(U.get());
        auto *F = dyn_cast<Function>(Entry->getOperand(0)->stripPointerCasts());
        StringRef Text = annotationText(Entry);
        if (F && Text.consume_front(InterruptPrefix))
            addInterrupt(Found, *F, Text);
    }
    return Found;
}

// The loader finds these by name in a library built with -fvisibility=hidden.
void exportAs(Function &F, StringRef Name) {
    if (Function *Taken = F.getParent()->getFunction(Name); Taken && Taken != &F)
        return reportError(*Taken, "function name " + Name, "it is reserved for the simulator's entry point");
    F.setName(Name);
    F.setLinkage(GlobalValue::ExternalLinkage);
    F.setVisibility(GlobalValue::DefaultVisibility);
    F.setDSOLocal(false);
}

void exportMain(Module &M) {
    Function *Main = M.getFunction("main");
    if (!Main || Main->isDeclaration())
        return;
    if (!Main->arg_empty())
        return reportError(*Main, "main with parameters", "firmware main is 'void main(void)'");
    exportAs(*Main, names::Main);
}

// Every file carries the marker; a file that defines an interrupt function
// defines it strongly so that its flags win at link time over the weak copies.
void emitPassInfo(Module &M, StringRef Profile, const Interrupts &Found) {
    LLVMContext &Ctx = M.getContext();
    auto *I32 = Type::getInt32Ty(Ctx);
    IRBuilder<> B(Ctx);
    Constant *Name = B.CreateGlobalStringPtr(Profile, "__pic18_profile", 0, &M);
    auto *InfoTy = StructType::get(Ctx, {I32, I32, Name->getType(), I32, I32});
    Constant *Info = ConstantStruct::get(
        InfoTy, {ConstantInt::get(I32, PIC18_PASS_MAGIC), ConstantInt::get(I32, PIC18_ABI_VERSION), Name,
                 ConstantInt::get(I32, Found.High != nullptr), ConstantInt::get(I32, Found.Low != nullptr)});
    bool Strong = Found.High || Found.Low;
    auto *GV = new GlobalVariable(M, InfoTy, true, Strong ? GlobalValue::ExternalLinkage : GlobalValue::WeakAnyLinkage,
                                  Info, names::PassInfo);
    GV->setVisibility(GlobalValue::DefaultVisibility);
}

} // namespace

void exportEntryPoints(Module &M, StringRef Profile) {
    Interrupts Found = findInterrupts(M);
    if (Found.High)
        exportAs(*Found.High, names::IsrHigh);
    if (Found.Low)
        exportAs(*Found.Low, names::IsrLow);
    exportMain(M);
    emitPassInfo(M, Profile, Found);
}

} // namespace pic18
