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

// A write of one byte computed only from reads of the same location and
// constants, through single-use and/or/xor/shifts in its block (how clang
// expands LATCbits.LATC0 = 1 or LATCbits.LATC0 ^= 1), that sets, clears or
// toggles one bit: one BSF/BCF/BTG. For such a write or any read or op of it:
// the write; null otherwise.
const llvm::Instruction *singleBitUpdate(const llvm::Instruction &I);
// The first read of that update, which carries its cost.
const llvm::Instruction *firstRead(const llvm::Instruction &Write);
// That update toggles its bit through more than one op: the code clang
// makes of a bit-field toggle (b.f ^= 1, b.f = !b.f), which not every
// compiler turns into one BTG.
bool isFieldToggle(const llvm::Instruction &Write);

// "x & (1 << k)" whose only users compare it with 0 for (in)equality.
bool isBitTest(const llvm::BinaryOperator &And);
// The bit test reads its operand straight from memory or an SFR, so the
// read and the test are one BTFSx instruction.
bool isBitTestOfRead(const llvm::BinaryOperator &And);

} // namespace pic18
