// The pic18 pass plugin: registers the pass at the end of clang's optimisation
// pipeline (which LLVM 14 also runs at -O0) and as "pic18" for opt.
#include "CostModel.h"
#include "CycleCharging.h"
#include "Diagnostics.h"
#include "EntryPoints.h"
#include "HostCalls.h"
#include "Runtime.h"
#include "SfrLowering.h"
#include "SpinLoops.h"
#include "WaitLoops.h"
#include "Widths.h"

#include "llvm/IR/Module.h"
#include "llvm/Passes/PassBuilder.h"
#include "llvm/Passes/PassPlugin.h"
#include "llvm/Support/CommandLine.h"

using namespace llvm;

namespace pic18 {
namespace {

cl::opt<std::string> ProfileOption("pic18-profile", cl::init("xc8-pro"),
                                   cl::desc("PIC18 cost profile: a table in " PIC18_COST_DIR));
cl::opt<std::string> OverlayOption("pic18-cost-table", cl::value_desc("file"),
                                   cl::desc("cost table entries that replace or extend the profile's"));
cl::opt<bool> ExplainOption("pic18-explain-costs", cl::desc("print every instruction's cost in Tcy to standard error"));

Expected<CostTable> loadCostTable() {
    Expected<CostTable> Table = CostTable::loadProfile(PIC18_COST_DIR, ProfileOption);
    if (Table && !OverlayOption.empty())
        if (Error E = Table->overlay(OverlayOption))
            return E;
    return Table;
}

std::vector<Function *> definedFunctions(Module &M) {
    std::vector<Function *> Defined;
    for (Function &F : M)
        if (!F.isDeclaration())
            Defined.push_back(&F);
    return Defined;
}

struct Pic18Pass : PassInfoMixin<Pic18Pass> {
    PreservedAnalyses run(Module &M, ModuleAnalysisManager &) {
        Expected<CostTable> Table = loadCostTable();
        if (!Table) {
            reportError(M.getContext(), toString(Table.takeError()));
            return PreservedAnalyses::all();
        }
        exportEntryPoints(M, Table->profile());
        Runtime Rt(M);
        CostModel Costs(*Table, M.getDataLayout());
        std::vector<Function *> Functions = definedFunctions(M);
        for (Function *F : Functions) {
            rejectHostCalls(*F);
            SfrLowering(Rt).run(*F);
        }
        for (Function *F : Functions) {
            if (!Costs.overrideOf(*F)) { // a fixed-cost function's callers pay for it
                separateWaitLoops(*F);
                Widths W(*F);
                Costs.useWidths(&W);
                if (ExplainOption)
                    explainCosts(*F, Costs, errs());
                chargeCycles(*F, Costs, Rt, findSpinLoops(*F, Costs, Rt));
                Costs.useWidths(nullptr);
            }
            removeCostOnlyCalls(*F);
        }
        return PreservedAnalyses::none();
    }
    static bool isRequired() { return true; } // also under optnone (-O0)
};

void registerCallbacks(PassBuilder &PB) {
    PB.registerOptimizerLastEPCallback([](ModulePassManager &MPM, OptimizationLevel) { MPM.addPass(Pic18Pass()); });
    PB.registerPipelineParsingCallback(
        [](StringRef Name, ModulePassManager &MPM, ArrayRef<PassBuilder::PipelineElement>) {
            if (Name != "pic18")
                return false;
            MPM.addPass(Pic18Pass());
            return true;
        });
}

} // namespace
} // namespace pic18

extern "C" LLVM_ATTRIBUTE_WEAK __attribute__((visibility("default"))) PassPluginLibraryInfo llvmGetPassPluginInfo() {
    return {LLVM_PLUGIN_API_VERSION, "pic18", "1", pic18::registerCallbacks};
}
