#include "Segments.h"

#include "llvm/IR/BasicBlock.h"
#include "llvm/IR/Instruction.h"
#include "llvm/IR/Instructions.h"

using namespace llvm;

namespace pic18 {

std::vector<Segment> planSegments(BasicBlock &BB, const CostModel &Costs) {
    std::vector<Segment> Segments;
    Segment Current{&*BB.getFirstInsertionPt(), {}};
    for (PHINode &Phi : BB.phis()) // charged where the block starts
        Current.Charge.Fixed += Costs.of(Phi).Fixed;
    for (Instruction &I : make_range(BB.getFirstInsertionPt(), BB.end())) {
        Cost C = Costs.of(I);
        if (C.Count && &I != Current.Start) {
            Segments.push_back(Current);
            Current = {&I, {}};
        }
        Current.Charge.Fixed += C.Fixed;
        if (C.Count)
            Current.Charge = {Current.Charge.Fixed, C.Count, C.PerCount};
        if (Costs.endsSegment(I) && !I.isTerminator()) {
            Segments.push_back(Current);
            Current = {I.getNextNode(), {}};
        }
    }
    Segments.push_back(Current);
    return Segments;
}

} // namespace pic18
