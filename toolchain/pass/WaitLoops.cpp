#include "WaitLoops.h"

#include "SpinLoops.h"

#include "llvm/ADT/SetVector.h"
#include "llvm/Analysis/LoopInfo.h"
#include "llvm/IR/Dominators.h"
#include "llvm/IR/Instructions.h"

using namespace llvm;

namespace pic18 {
namespace {

using BlockSet = SmallSetVector<BasicBlock *, 8>;

// The merged latch LoopSimplify makes when a header has several back edges:
// a block holding only "br label %header", entered from each old latch.
BasicBlock *mergedLatch(const Loop &L) {
    BasicBlock *Latch = L.getLoopLatch();
    if (!Latch || Latch == L.getHeader() || Latch->size() != 1 || Latch->getSinglePredecessor())
        return nullptr;
    return Latch;
}

// Blocks reached from a side-effect-free header through side-effect-free
// blocks of the loop; empty if the header has side effects.
BlockSet pureRegion(const Loop &L) {
    BlockSet Region;
    if (!isSideEffectFree(*L.getHeader()))
        return Region;
    Region.insert(L.getHeader());
    for (unsigned N = 0; N < Region.size(); ++N)
        for (BasicBlock *Succ : successors(Region[N]))
            if (L.contains(Succ) && isSideEffectFree(*Succ))
                Region.insert(Succ);
    return Region;
}

void bypass(BasicBlock &Latch, BasicBlock &Header) {
    SmallVector<BasicBlock *, 4> Preds(predecessors(&Latch));
    for (BasicBlock *Pred : Preds)
        Pred->getTerminator()->replaceSuccessorWith(&Latch, &Header);
    Latch.eraseFromParent();
}

// Edges into the header from outside the pure region (the loop entry and the
// other latches) go to a new outer header just before it, a fall-through.
void separate(BasicBlock &Header, const BlockSet &Pure) {
    SmallVector<BasicBlock *, 4> Outer;
    for (BasicBlock *Pred : predecessors(&Header))
        if (!Pure.count(Pred))
            Outer.push_back(Pred);
    auto *OuterHeader = BasicBlock::Create(Header.getContext(), "pic18.outer", Header.getParent(), &Header);
    BranchInst::Create(&Header, OuterHeader);
    for (BasicBlock *Pred : Outer)
        Pred->getTerminator()->replaceSuccessorWith(&Header, OuterHeader);
}

bool trySeparate(Loop &L) {
    BasicBlock *Header = L.getHeader();
    BasicBlock *Latch = mergedLatch(L);
    if (!Latch || isa<PHINode>(Header->front()))
        return false;
    BlockSet Pure = pureRegion(L);
    if (none_of(predecessors(Latch), [&](BasicBlock *Pred) { return Pure.count(Pred); }))
        return false; // no side-effect-free way around
    Pure.remove(Latch);
    bypass(*Latch, *Header);
    separate(*Header, Pure);
    return true;
}

// One loop at a time: a change makes the loop analysis stale.
bool separateOne(Function &F) {
    DominatorTree DT(F);
    LoopInfo LI(DT);
    for (Loop *L : LI.getLoopsInPreorder())
        if (trySeparate(*L))
            return true;
    return false;
}

} // namespace

void separateWaitLoops(Function &F) {
    while (separateOne(F)) {
    }
}

} // namespace pic18
