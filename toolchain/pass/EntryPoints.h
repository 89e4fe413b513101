// Exports the firmware's entry points under the loader's fixed names:
// main -> __pic18_main, the __interrupt(high_priority) function ->
// __pic18_isr_high, the low-priority one -> __pic18_isr_low, and emits the
// __pic18_pass_info marker.
#pragma once

#include "llvm/ADT/StringRef.h"

namespace llvm {
class Module;
}

namespace pic18 {

void exportEntryPoints(llvm::Module &M, llvm::StringRef Profile);

} // namespace pic18
