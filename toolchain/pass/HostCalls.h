// Calls firmware cannot make: the host C library's process and console
// functions (exit, abort, puts, printf, ...). On the PIC18 there is no
// process to end and no console; on the host they would end the simulator or
// mix the firmware's text into its output. Each is a compile error naming the
// call.
#pragma once

namespace llvm {
class Function;
} // namespace llvm

namespace pic18 {

void rejectHostCalls(const llvm::Function &F);

} // namespace pic18
