// The estimated PIC18 cost, in Tcy, of each IR instruction, from a CostTable.
// See docs/cost-model.md for the rules and the figures behind them.
#pragma once

#include "CostTable.h"

#include "llvm/ADT/Optional.h"

#include <cstdint>

namespace llvm {
class BinaryOperator;
class CallBase;
class DataLayout;
class Function;
class Instruction;
class IntrinsicInst;
class PHINode;
class Type;
class Value;
class raw_ostream;
} // namespace llvm

namespace pic18 {

class Widths;

// Fixed + Count * PerCount Tcy; Count is a run-time value (a _delay() argument
// or a memcpy length) or null.
struct Cost {
    uint64_t Fixed = 0;
    llvm::Value *Count = nullptr;
    uint64_t PerCount = 0;
};

class CostModel {
public:
    CostModel(const CostTable &Table, const llvm::DataLayout &DL) : Table(Table), DL(DL) {}

    // The widths of the function whose instructions are costed next; without
    // them every operation is charged at its IR type's width.
    void useWidths(const Widths *W) { Narrow = W; }

    Cost of(const llvm::Instruction &I) const;
    // Charged once at function entry (interrupt prologues).
    uint64_t entryCost(const llvm::Function &F) const;
    // N for a "function.NAME = N" entry: calls cost N and the body is free.
    llvm::Optional<uint64_t> overrideOf(const llvm::Function &F) const;
    // An SFR access or a call into firmware: what follows must be charged
    // after it, so it closes a cost segment.
    bool endsSegment(const llvm::Instruction &I) const;

private:
    uint64_t plain(const llvm::Instruction &I) const;
    Cost call(const llvm::CallBase &Call) const;
    Cost intrinsic(const llvm::IntrinsicInst &II) const;
    uint64_t otherCall(const llvm::CallBase &Call) const;
    llvm::Optional<uint64_t> library(llvm::StringRef Name) const;
    bool isFirmwareCall(const llvm::CallBase &Call) const;

    uint64_t add(const llvm::Instruction &I) const;
    uint64_t loopCarried(const llvm::PHINode &Phi) const;
    uint64_t logic(const llvm::BinaryOperator &Op) const;
    llvm::Optional<uint64_t> bitUpdate(const llvm::Instruction &I) const;
    uint64_t shift(const llvm::BinaryOperator &Op) const;
    uint64_t compare(const llvm::Instruction &Cmp) const;
    uint64_t extend(const llvm::Instruction &I, llvm::StringRef Key) const;
    uint64_t gep(const llvm::Instruction &I) const;
    uint64_t branch(const llvm::Instruction &I) const;
    uint64_t switchCost(const llvm::Instruction &I) const;
    uint64_t ret(const llvm::Instruction &I) const;
    uint64_t ramRead(const llvm::Instruction &I) const;
    uint64_t ramWrite(const llvm::Instruction &I) const;
    uint64_t sfrRead(const llvm::CallBase &Call) const;
    uint64_t sfrWrite(const llvm::CallBase &Call) const;
    uint64_t storedBytes(const llvm::Value *V, uint64_t StoreCost) const;
    uint64_t selectBytes(const llvm::Instruction &I) const;

    uint64_t width(llvm::StringRef Op, llvm::Type *Ty, Growth G = Growth::Linear) const;
    uint64_t width(llvm::StringRef Op, const llvm::Instruction &I, Growth G = Growth::Linear) const;
    unsigned resultBits(const llvm::Instruction &I) const;
    unsigned operandBits(const llvm::Value &V) const;
    uint64_t get(llvm::StringRef Key) const { return Table.get(Key); }

    const CostTable &Table;
    const llvm::DataLayout &DL;
    const Widths *Narrow = nullptr;
};

// Every instruction of F with the Tcy it is charged, for pic18-cc
// --explain-costs.
void explainCosts(const llvm::Function &F, const CostModel &Costs, llvm::raw_ostream &OS);

// Marks an instruction the pass created only to split or merge the bytes of
// an SFR or pointer access: it stands for no PIC18 code and costs nothing.
void markGlue(llvm::Instruction &I);

// Bytes a value of this type occupies on the PIC18: pointers are 16-bit and
// double is the same 32-bit format as float.
uint64_t picBytes(llvm::Type *Ty);

} // namespace pic18
