// Instruction shapes that the PIC18 executes in fewer instructions than the
// IR suggests: a read-modify-write of one location (ADDWF f,F; BSF/BCF/BTG f,b)
// and a one-bit test (BTFSS/BTFSC f,b). They apply alike to RAM (loads and
// stores) and to SFRs (the __pic18_sfr_read/_write calls of SfrLowering).
#pragma once

namespace llvm {
class BinaryOperator;
class Instruction;
class Value;
} // namespace llvm

namespace pic18 {

// A read or write of one location: a simple load/store or an SFR call.
struct Access {
    const llvm::Value *Location; // pointer, or the SFR address operand
    const llvm::Value *Stored;   // null for a read
};
bool asAccess(const llvm::Instruction &I, Access &Out);

// For a write of op(read(L), x) to the same L, in one block, with the read and
// op used only there: the op. Null otherwise.
const llvm::BinaryOperator *inPlaceUpdate(const llvm::Instruction &Write);
// The write of the in-place update that Read starts, or null.
const llvm::Instruction *inPlaceWriteOf(const llvm::Instruction &Read);
// The op is the middle of an in-place update.
bool isInPlaceOp(const llvm::BinaryOperator &Op);

// and/or/xor of an 8-bit value with a constant that changes exactly one bit.
bool isSingleBitOp(const llvm::BinaryOperator &Op);
// "x & (1 << k)" whose only users compare it with 0 for (in)equality.
bool isBitTest(const llvm::BinaryOperator &And);
// The bit test reads its operand straight from memory or an SFR, so the
// read and the test are one BTFSx instruction.
bool isBitTestOfRead(const llvm::BinaryOperator &And);

} // namespace pic18
