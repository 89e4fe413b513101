// A cost table: "key = Tcy" entries read from a profile file in
// toolchain/costs/ (see docs/cost-model.md), optionally overlaid by a user
// file. A profile must define every base key; an overlay may redefine any of
// them and add "function.NAME" and "lib.NAME" entries.
#pragma once

#include "llvm/ADT/Optional.h"
#include "llvm/ADT/StringMap.h"
#include "llvm/Support/Error.h"

#include <cstdint>
#include <string>

namespace pic18 {

// How an operation's cost grows past the widest key (32 bits): additions and
// moves grow with the number of 32-bit words, multiplication and division
// with its square.
enum class Growth { Linear, Quadratic };

class CostTable {
public:
    // Reads <Dir>/<Profile>.cost and checks that it defines every base key.
    static llvm::Expected<CostTable> loadProfile(llvm::StringRef Dir, llvm::StringRef Profile);
    // Entries of Path replace or extend the profile's.
    llvm::Error overlay(llvm::StringRef Path);

    const std::string &profile() const { return Profile; }
    // A base key; always present once loadProfile succeeded.
    uint64_t get(llvm::StringRef Key) const;
    llvm::Optional<uint64_t> lookup(llvm::StringRef Key) const;
    // "<Op>.8/16/32" for an operand of Bits bits: the narrowest defined key
    // that is at least as wide, or the 32-bit key scaled by Growth.
    uint64_t byWidth(llvm::StringRef Op, unsigned Bits, Growth G = Growth::Linear) const;

private:
    llvm::Error parse(llvm::StringRef Path);

    llvm::StringMap<uint64_t> Entries;
    std::string Profile;
};

} // namespace pic18
