#include "Diagnostics.h"

#include "llvm/IR/DebugInfoMetadata.h"
#include "llvm/IR/DiagnosticInfo.h"
#include "llvm/IR/DiagnosticPrinter.h"
#include "llvm/IR/Function.h"
#include "llvm/IR/Instruction.h"

using namespace llvm;

namespace pic18 {
namespace {

// A plain error message for clang's and opt's diagnostic printers.
class ModuleError : public DiagnosticInfo {
public:
    explicit ModuleError(const Twine &Message) : DiagnosticInfo(kind(), DS_Error), Message(Message.str()) {}
    void print(DiagnosticPrinter &DP) const override { DP << Message; }

private:
    static int kind() {
        static const int Kind = getNextAvailablePluginDiagnosticKind();
        return Kind;
    }
    std::string Message;
};

std::string where(const Function &F, const DebugLoc &Loc) {
    std::string Text = (" in function " + F.getName()).str();
    if (const DILocation *DL = Loc.get())
        Text += (" (" + DL->getFilename() + ":" + Twine(DL->getLine()) + ")").str();
    return Text;
}

void report(const Function &F, const DebugLoc &Loc, const Twine &What, const Twine &Why) {
    std::string Message = ("pic18-pass: " + What + where(F, Loc) + ": " + Why).str();
    F.getContext().diagnose(DiagnosticInfoUnsupported(F, Message, Loc));
}

} // namespace

void reportError(const Instruction &I, const Twine &What, const Twine &Why) {
    report(*I.getFunction(), I.getDebugLoc(), What, Why);
}

void reportError(const Function &F, const Twine &What, const Twine &Why) {
    DebugLoc Loc;
    if (DISubprogram *SP = F.getSubprogram())
        Loc = DILocation::get(F.getContext(), SP->getLine(), 0, SP);
    report(F, Loc, What, Why);
}

void reportError(LLVMContext &Ctx, const Twine &Message) { Ctx.diagnose(ModuleError("pic18-pass: " + Message)); }

} // namespace pic18
