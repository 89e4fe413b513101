// Gives back their own loop to waits like `for (;;) { while (!flag); work(); }`.
// With no PHI to tell them apart, LLVM merges such nested loops into one loop
// headed by the wait's test, whose back edges meet in an empty block; the wait
// is then no spin loop, only part of one with side effects. This bypasses the
// empty block (each latch branches to the header itself, as PIC18 code does)
// and moves the header's other incoming edges to a new block in front of it,
// leaving the side-effect-free cycles through the header as the inner loop.
#pragma once

namespace llvm {
class Function;
}

namespace pic18 {

void separateWaitLoops(llvm::Function &F);

} // namespace pic18
