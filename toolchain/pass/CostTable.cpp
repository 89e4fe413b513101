#include "CostTable.h"

#include "llvm/ADT/STLExtras.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringSet.h"
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/Path.h"

using namespace llvm;

namespace pic18 {
namespace {

// Every key a profile must define, grouped as in docs/cost-model.md.
constexpr const char *BaseKeys[] = {
    "add.8",
    "add.16",
    "add.32",
    "logic.8",
    "logic.16",
    "logic.32",
    "shift.8",
    "shift.16",
    "shift.32",
    "shift.var.8",
    "shift.var.16",
    "shift.var.32",
    "shift.nibble.8",
    "shift.nibble.16",
    "shift.nibble.32",
    "shift.byte",
    "cmp.8",
    "cmp.16",
    "cmp.32",
    "cmp.zero.8",
    "cmp.zero.16",
    "cmp.zero.32",
    "mul.8",
    "mul.16",
    "mul.32",
    "div.8",
    "div.16",
    "div.32",
    "rem.8",
    "rem.16",
    "rem.32",
    "ext.zero",
    "ext.sign",
    "float.add",
    "float.mul",
    "float.div",
    "float.cmp",
    "float.neg",
    "float.itof",
    "float.ftoi",
    "load.global",
    "store.global",
    "load.local",
    "store.local",
    "load.ptr",
    "store.ptr",
    "load.rom",
    "ptr.setup",
    "ptr.generic",
    "bank.select",
    "store.zero",
    "imm.byte",
    "move.byte",
    "inplace.write",
    "phi.byte",
    "br",
    "br.cond",
    "switch.base",
    "switch.case",
    "switch.table",
    "switch.table.cases",
    "call",
    "call.arg.byte",
    "call.indirect",
    "ret.byte",
    "sfr.read",
    "sfr.write",
    "bit.rmw",
    "bit.field.toggle",
    "bit.test",
    "isr.high.prologue",
    "isr.high.epilogue",
    "isr.low.prologue",
    "isr.low.epilogue",
    "mem.copy.byte",
    "mem.set.byte",
};

bool isBaseKey(StringRef Key) { return is_contained(BaseKeys, Key); }

bool isKnownKey(StringRef Key) {
    return isBaseKey(Key) || (Key.consume_front("function.") && !Key.empty()) ||
           (Key.consume_front("lib.") && !Key.empty());
}

Error lineError(StringRef Path, unsigned Line, const Twine &Message) {
    return createStringError(inconvertibleErrorCode(), "%s:%u: %s", Path.str().c_str(), Line, Message.str().c_str());
}

} // namespace

Expected<CostTable> CostTable::loadProfile(StringRef Dir, StringRef Profile) {
    SmallString<256> Path(Dir);
    sys::path::append(Path, Profile + ".cost");
    CostTable Table;
    Table.Profile = Profile.str();
    if (Error E = Table.parse(Path))
        return E;
    for (const char *Key : BaseKeys)
        if (!Table.Entries.count(Key))
            return createStringError(inconvertibleErrorCode(), "%s: missing key '%s'", Path.c_str(), Key);
    return Table;
}

Error CostTable::overlay(StringRef Path) { return parse(Path); }

// Lines are "key = N", optionally followed by "# comment"; blank lines and
// comment lines are ignored. A key may appear once per file.
Error CostTable::parse(StringRef Path) {
    ErrorOr<std::unique_ptr<MemoryBuffer>> Buffer = MemoryBuffer::getFile(Path);
    if (!Buffer)
        return createStringError(Buffer.getError(), "cannot read cost table %s: %s", Path.str().c_str(),
                                 Buffer.getError().message().c_str());
    StringSet<> Seen;
    SmallVector<StringRef, 0> Lines;
    (*Buffer)->getBuffer().split(Lines, '\n');
    for (unsigned N = 0; N < Lines.size(); ++N) {
        StringRef Line = Lines[N].split('#').first.trim();
        if (Line.empty())
            continue;
        auto [Key, Value] = Line.split('=');
        Key = Key.trim();
        Value = Value.trim();
        uint64_t Cycles;
        if (!Line.contains('=') || Key.empty())
            return lineError(Path, N + 1, "expected 'key = cycles'");
        if (!isKnownKey(Key))
            return lineError(Path, N + 1, "unknown key '" + Key + "'");
        if (Value.getAsInteger(10, Cycles))
            return lineError(Path, N + 1, "'" + Value + "' is not a cycle count");
        if (!Seen.insert(Key).second)
            return lineError(Path, N + 1, "duplicate key '" + Key + "'");
        Entries[Key] = Cycles;
    }
    return Error::success();
}

uint64_t CostTable::get(StringRef Key) const {
    assert(isBaseKey(Key) && "not a base key");
    return Entries.lookup(Key);
}

Optional<uint64_t> CostTable::lookup(StringRef Key) const {
    auto It = Entries.find(Key);
    if (It == Entries.end())
        return None;
    return It->second;
}

uint64_t CostTable::byWidth(StringRef Op, unsigned Bits, Growth G) const {
    for (unsigned Width : {8u, 16u, 32u})
        if (Bits <= Width)
            if (Optional<uint64_t> Cost = lookup((Op + "." + Twine(Width)).str()))
                return *Cost;
    uint64_t Words = (Bits + 31) / 32;
    return get((Op + ".32").str()) * (G == Growth::Quadratic ? Words * Words : Words);
}

} // namespace pic18
