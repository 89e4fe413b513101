// Inserts a function's cycle accounting. At the start of each cost segment
// with cost k (see Segments.h):
//     __pic18_clock.cycles += k;
//     if (__pic18_clock.cycles >= __pic18_clock.horizon) __pic18_sync();  // cold
// At a spin loop's header the first check also gets an else branch that calls
// __pic18_spin(&loop). Interrupt functions charge their prologue at entry
// and their epilogue before each return (via the cost model).
#pragma once

#include "SpinLoops.h"

namespace llvm {
class Function;
}

namespace pic18 {

class CostModel;
class Runtime;

void chargeCycles(llvm::Function &F, const CostModel &Costs, Runtime &Rt, const SpinLoops &Spins);

// Deletes the calls that only carried a cost: Nop(), _delay(n), CLRWDT().
void removeCostOnlyCalls(llvm::Function &F);

} // namespace pic18
