#!/usr/bin/env python3
"""Generate the PIC18F258 headers from gputils' p18f258.inc.

Usage: gen_p18f258.py P18F258_INC OUT_DIR
       gen_p18f258.py --sdcc P18F258_INC INCLUDE_DIR LIB_DIR

Writes, into OUT_DIR:
  p18f258.h        for firmware: NAME is a byte of __pic18_sfr[], NAMEbits an
                   XC8-style bit-field union over it, an XL/XH pair a 16-bit X
  xc.h             the XC8 idioms (__interrupt, Nop, delays, ...) over it
  pic18/sfr_map.h  the same register map for the simulator, in C++

With --sdcc, the same names for SDCC's PIC16 port building for the real part:
  INCLUDE_DIR/pic18f258.h  SDCC's device header (included by pic18fregs.h)
  LIB_DIR/pic18f258.c      the SFR definitions of SDCC's libdev18f258.lib

Every register name, address and bit position comes from the .inc; this
script knows only the shape of the generated code.  Decisions it takes on the
.inc's quirks are printed as notes.
"""

import os
import re
import sys
from dataclasses import dataclass, field

PROG = os.path.basename(sys.argv[0])

HEX = r"H'([0-9A-Fa-f]+)'"
EQU_RE = re.compile(rf"^(\w+)\s+EQU\s+{HEX}\s*(;.*)?$")
SUBST_RE = re.compile(r"^#define\s+(\w+)\s+(\w+)\b")
BUILD_RE = re.compile(r"^;\s*Build date\s*:\s*(.*?)\s*$")
REGS_RE = re.compile(r"^;-+\s*Register Files\b")
BITS_RE = re.compile(r"^;-+\s*(\w+)\s+Bits\b")
BANNER_RE = re.compile(r"^;={20,}")
MAXRAM_RE = re.compile(rf"^__MAXRAM\s+{HEX}")
BADRAM_RE = re.compile(rf"^__BADRAM\s+{HEX}(?:\s*-\s*{HEX})?")
CONFIG_RE = re.compile(rf"^_(CONFIG\w+)\s+EQU\s+{HEX}")
DEFINE_RE = re.compile(r"^#define\s+(\w+)", re.M)
MEMBER_RE = re.compile(r"^\s+unsigned char (\w+)\s*:", re.M)


class GenError(Exception):
    """A problem with the input; reported as one line."""


# ---------------------------------------------------------------- parsing


@dataclass
class Inc:
    """What the .inc says, in file order."""
    regs: list = field(default_factory=list)           # (name, addr)
    bit_sections: list = field(default_factory=list)   # (register, [[(bit, pos)]])
    substitutions: dict = field(default_factory=dict)  # "#define DDRA TRISA"
    build: str = ""
    maxram: int | None = None
    badram: list = field(default_factory=list)         # (first, last)
    config: list = field(default_factory=list)         # (name, addr)


def parse_inc(text, path):
    inc = Inc()
    state = "preamble"
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        where = f"{path}:{n}"
        if m := BITS_RE.match(line):
            if state not in ("registers", "bits"):
                raise GenError(f"{where}: bit section outside the register part")
            inc.bit_sections.append((m[1], [[]]))
            state = "bits"
        elif REGS_RE.match(line):
            state = "registers"
        elif state in ("registers", "bits") and BANNER_RE.match(line):
            state = "tail"
        elif state == "preamble":
            parse_preamble_line(inc, line)
        elif state == "registers":
            parse_register_line(inc, line, where)
        elif state == "bits":
            parse_bit_line(inc.bit_sections[-1][1], line, where)
        else:
            parse_tail_line(inc, line)
    check_complete(inc, path)
    return inc


def parse_preamble_line(inc, line):
    if m := SUBST_RE.match(line):
        inc.substitutions[m[1]] = m[2]
    elif m := BUILD_RE.match(line):
        inc.build = m[1]


def parse_register_line(inc, line, where):
    if not line or line.startswith(";"):
        return
    m = EQU_RE.match(line)
    if not m or int(m[2], 16) > 0xFFFF:
        raise GenError(f"{where}: not a register definition: {line!r}")
    inc.regs.append((m[1], int(m[2], 16)))


def parse_bit_line(groups, line, where):
    """Blank lines separate the groups (alternate names) of a bit section."""
    if not line:
        if groups[-1]:
            groups.append([])
        return
    if line.startswith(";"):
        return
    m = EQU_RE.match(line)
    if not m or int(m[2], 16) > 7:
        raise GenError(f"{where}: not a bit definition: {line!r}")
    groups[-1].append((m[1], int(m[2], 16)))


def parse_tail_line(inc, line):
    if m := MAXRAM_RE.match(line):
        inc.maxram = int(m[1], 16)
    elif m := BADRAM_RE.match(line):
        inc.badram.append((int(m[1], 16), int(m[2] or m[1], 16)))
    elif m := CONFIG_RE.match(line):
        inc.config.append((m[1], int(m[2], 16)))


def check_complete(inc, path):
    missing = [what for what, have in (
        ("register definitions", inc.regs), ("bit sections", inc.bit_sections),
        ("__MAXRAM", inc.maxram is not None), ("__BADRAM", inc.badram)) if not have]
    if missing:
        raise GenError(f"{path}: not a gputils PIC18 header (no {', no '.join(missing)})")
    names = {}
    for name, addr in inc.regs:
        if names.setdefault(name, addr) != addr:
            raise GenError(f"{path}: register {name} defined at two addresses")
    for name, addr in inc.regs:
        if addr > inc.maxram or any(a <= addr <= b for a, b in inc.badram):
            raise GenError(f"{path}: register {name} at 0x{addr:03X} is outside implemented RAM")
    for _, groups in inc.bit_sections:
        if not groups[-1]:
            groups.pop()


# ---------------------------------------------------------------- model


@dataclass
class Field:
    name: str
    lsb: int
    width: int = 1


@dataclass
class Register:
    addr: int
    names: list                # 8-bit names; names[0] is the register's own
    groups: list = field(default_factory=list)  # lists of Field, one per .inc group

    def fields(self):
        return [f for g in self.groups for f in g]


@dataclass
class Wide:
    name: str
    addr: int                  # of the low byte


@dataclass
class Model:
    regs: list                 # Register, by address
    wide: list                 # Wide, by address
    size: int                  # bytes of data memory
    unimplemented: list        # (first, last) inside SFR space
    config: list
    build: str

    def sfr_names(self):
        named = [(n, r.addr) for r in self.regs for n in r.names]
        return sorted(named + [(w.name, w.addr) for w in self.wide], key=lambda x: x[1])


def build_model(inc, reserved, notes):
    wide, dropped = find_wide(inc.regs, notes)
    regs = group_by_address(inc, dropped)
    attach_bits(regs, inc, notes)
    resolve_collisions(regs, wide, reserved, notes)
    add_derived_fields(regs, macro_names(regs, wide) | reserved, notes)
    first = min(r.addr for r in regs)
    size = inc.maxram + 1
    holes = [(max(a, first), min(b, size - 1)) for a, b in inc.badram if b >= first and a < size]
    return Model(regs, wide, size, sorted(holes), inc.config, inc.build)


def find_wide(regs, notes):
    """XC8-style 16-bit names X for registers XL, XH at consecutive addresses.

    The .inc also names the low byte of such a pair X (TMR1 EQU TMR1L, an
    MPASM convenience); that 8-bit X gives way to the 16-bit one.  A 24-bit
    XL/XH/XU (TBLPTR, TOS) gets no combined name: the pass splits only 8- and
    16-bit accesses, and an 8-bit X would silently drop the upper bytes of
    `TBLPTR = addr`, so firmware must use the byte names there.
    """
    addr_of = dict(regs)
    wide, dropped = [], set()
    for name, addr in regs:
        base = name[:-1]
        if not name.endswith("L") or addr_of.get(base + "H") != addr + 1:
            continue
        if addr_of.get(base, addr) != addr:
            notes.append(f"no 16-bit {base}: that name is the register at 0x{addr_of[base]:03X}")
        elif addr_of.get(base + "U") == addr + 2:
            notes.append(f"{base} is 24 bits ({name}/{base}H/{base}U): no {base} name, "
                         "use the byte registers")
            dropped.add(base)
        else:
            wide.append(Wide(base, addr))
            dropped.add(base)
    return wide, dropped


def group_by_address(inc, dropped):
    by_addr = {}
    for name, addr in inc.regs:
        if name not in dropped:
            by_addr.setdefault(addr, []).append(name)

    def is_alias(name, names):
        # MPASM aliases: the 17Cxxx DDRx substitutes, X for XL (PC for PCL).
        return name in inc.substitutions or name + "L" in names

    return [Register(a, sorted(ns, key=lambda n: is_alias(n, ns))) for a, ns in sorted(by_addr.items())]


def attach_bits(regs, inc, notes):
    """Each bit section joins its register's union; a section repeated under an
    alias (INTCON1 for INTCON, DDRA for TRISA) adds only what is new."""
    by_name = {n: r for r in regs for n in r.names}
    stripped = []
    for section, groups in inc.bit_sections:
        reg = by_name.get(section) or by_name.get(inc.substitutions.get(section))
        if reg is None:
            notes.append(f"bits of unknown register {section} ignored")
            continue
        for group in groups:
            add_group(reg, [Field(strip_suffix(bit, section, stripped), pos) for bit, pos in group])
    if stripped:
        notes.append(f"bit names made unique by a _REGISTER suffix lose it: {', '.join(stripped[:4])}, ...")


def strip_suffix(bit, section, stripped):
    """MPASM names RB0 of PORTB 'RB0_PORTB' (its names are global); a union
    member needs no such suffix, and XC8 calls it PORTBbits.RB0."""
    suffix = "_" + section
    if not bit.endswith(suffix):
        return bit
    stripped.append(bit)
    return bit[:-len(suffix)]


def add_group(reg, group):
    known = {f.name: f.lsb for f in reg.fields()}
    new = []
    for f in group:
        if f.name not in known:
            known[f.name] = f.lsb
            new.append(f)
        elif known[f.name] != f.lsb:
            raise GenError(f"{reg.names[0]}: bit {f.name} at both {known[f.name]} and {f.lsb}")
    if new:
        reg.groups.append(new)


def macro_names(regs, wide):
    names = {n for r in regs for n in r.names} | {w.name for w in wide}
    return names | {n + "bits" for r in regs if r.groups for n in r.names}


def resolve_collisions(regs, wide, reserved, notes):
    """A member named like a macro breaks `REGbits.MEMBER` by expansion.  Only
    an alias macro may give way; a register's own name cannot."""
    members = {f.name for r in regs for f in r.fields()}
    for reg in regs:
        for alias in [n for n in reg.names[1:] if n in members]:
            with_bits = f" with {alias}bits" if reg.groups else ""
            notes.append(f"register alias {alias} dropped{with_bits}: it is also a bit name")
            reg.names.remove(alias)
    for w in [w for w in wide if w.name in members]:
        notes.append(f"16-bit name {w.name} dropped: it is also a bit name")
        wide.remove(w)
    clash = sorted(members & macro_names(regs, wide) | members & reserved)
    if clash:
        raise GenError(f"bit names equal to register or header macros: {', '.join(clash)}")


def add_derived_fields(regs, macros, notes):
    """As XC8 does: multi-bit fields (T0PS for T0PS0..T0PS2) and nX for NOT_X,
    each kind in its own group.  Skipped where the name is taken."""
    skipped = set()
    for reg in regs:
        taken = {f.name for f in reg.fields()}
        for derive in (multibit_fields, negated_aliases):
            group = []
            for f in derive(reg.fields()):
                if f.name in macros:
                    skipped.add(f.name)
                elif f.name not in taken:
                    group.append(f)
                    taken.add(f.name)
            if group:
                reg.groups.append(group)
    if skipped:
        notes.append(f"derived fields left out as they would be macro names: {', '.join(sorted(skipped))}")


def multibit_fields(fields):
    """PREFIX0, PREFIX1, ... at consecutive positions make a field PREFIX.
    A prefix ending in a digit is a name with a number in it (EID10, TXB0D00),
    not the start of a series."""
    pos = {f.name: f.lsb for f in fields}
    out = []
    for f in fields:
        prefix = f.name[:-1]
        if not f.name.endswith("0") or not prefix or prefix[-1].isdigit():
            continue
        width = 1
        while pos.get(f"{prefix}{width}") == f.lsb + width:
            width += 1
        if width > 1 and f"{prefix}{width}" not in pos:
            out.append(Field(prefix, f.lsb, width))
    return out


def negated_aliases(fields):
    return [Field(f.name.replace("NOT_", "n"), f.lsb, f.width) for f in fields if "NOT_" in f.name]


def pack(group):
    """Anonymous structs for a group: fields that share bits go to separate structs."""
    structs = []
    for f in sorted(group, key=lambda f: f.lsb):
        for s in structs:
            if s[-1].lsb + s[-1].width <= f.lsb:
                s.append(f)
                break
        else:
            structs.append([f])
    return structs


# ---------------------------------------------------------------- p18f258.h


C_PREAMBLE = """\
/* PIC18F258 registers for firmware compiled for the host.
 * Generated by toolchain/gen/gen_p18f258.py from gputils' {source}{build}.
 * Do not edit.
 *
 * Each register NAME is a byte of __pic18_sfr[] at the register's address,
 * NAMEbits the XC8-style bit-field union over it, and each XL/XH pair a
 * 16-bit X as in XC8.  The LLVM pass turns every access to __pic18_sfr into
 * simulator calls, splitting the 16-bit ones into bytes in XC8's order.
 * There are no bare bit-name macros: they would break NAMEbits.BIT. */
#ifndef PIC18_P18F258_H
#define PIC18_P18F258_H

#define _PIC18F258 1
#define __18F258 1

#ifdef __cplusplus
extern "C" {{
#endif
extern volatile unsigned char __pic18_sfr[{size}];
#ifdef __cplusplus
}}
#endif

/* The 16-bit names use this type: byte-aligned since pairs such as FSR0L/H
 * start at odd addresses, may_alias since the storage is a byte array. */
typedef unsigned short __attribute__((aligned(1), may_alias)) __pic18_sfr16_t;
"""


def c_header(model, source):
    build = f" (build {model.build})" if model.build else ""
    out = [C_PREAMBLE.format(source=source, build=build, size=model.size)]
    wide_at = {w.addr: w for w in model.wide}
    for reg in model.regs:
        out.append(f"/* 0x{reg.addr:03X} */")
        out += [f"#define {n} (__pic18_sfr[0x{reg.addr:03X}])" for n in reg.names]
        if w := wide_at.get(reg.addr):
            out.append(f"#define {w.name} (*(volatile __pic18_sfr16_t *)&__pic18_sfr[0x{w.addr:03X}])")
        if reg.groups:
            out += c_bits(reg)
        out.append("")
    out.append("#endif /* PIC18_P18F258_H */")
    return "\n".join(out) + "\n"


def c_bits(reg):
    t = f"{reg.names[0]}bits_t"
    out = ["typedef union {"]
    for group in reg.groups:
        for struct in pack(group):
            out += c_struct(struct)
    out.append(f"}} {t};")
    out.append(f'_Static_assert(sizeof({t}) == 1, "{t} is not one byte");')
    out += [f"typedef {t} {n}bits_t;" for n in reg.names[1:]]
    out += [f"#define {n}bits (*(volatile {t} *)&__pic18_sfr[0x{reg.addr:03X}])" for n in reg.names]
    return out


def c_struct(fields):
    out = ["    struct {"]
    pos = 0
    for f in fields:
        if f.lsb > pos:
            out.append(f"        unsigned char {'':<12} :{f.lsb - pos};")
        out.append(f"        unsigned char {f.name:<12} :{f.width};")
        pos = f.lsb + f.width
    out.append("    };")
    return out


# ---------------------------------------------------------------- xc.h

XC_H = """\
/* The XC8 idioms PIC18 firmware uses, for the host build.
 * Generated by toolchain/gen/gen_p18f258.py.  Do not edit.
 * The LLVM pass gives the annotations and __pic18_* calls their PIC18 meaning. */
#ifndef PIC18_XC_H
#define PIC18_XC_H

#include "p18f258.h"

/* Interrupt functions, found by the pass through their annotation:
 * __interrupt(high_priority) -> "pic18.interrupt.high_priority",
 * __interrupt(low_priority)  -> "pic18.interrupt.low_priority",
 * __interrupt()              -> "pic18.interrupt.".
 * high_priority and low_priority are only stringified, so they are no macros;
 * `used` keeps an ISR that nothing calls. */
#define __interrupt(...) __attribute__((annotate("pic18.interrupt." #__VA_ARGS__), used))

/* Placement by address or section means nothing on the host. */
#define __at(address)
#define __section(name)

/* XC8's one-bit type. */
#define __bit _Bool

/* Single instructions, provided by the simulator's firmware runtime. */
void __pic18_nop(void);
void __pic18_clrwdt(void);
#define Nop() __pic18_nop()
#define NOP() __pic18_nop()
#define CLRWDT() __pic18_clrwdt()
#define ClrWdt() __pic18_clrwdt()

/* Busy wait of n instruction cycles (Tcy = 4 clocks).  As in XC8 the us/ms
 * forms need the firmware to define _XTAL_FREQ (Fosc in Hz) before using
 * them; without it they fail to compile, naming _XTAL_FREQ. */
void __pic18_delay(unsigned long cycles);
#define _delay(n) __pic18_delay(n)
#define __delay_us(x) _delay((unsigned long)((x) * (_XTAL_FREQ / 4000000.0)))
#define __delay_ms(x) _delay((unsigned long)((x) * (_XTAL_FREQ / 4000.0)))

/* Global interrupt enable. */
#define ei() (INTCONbits.GIE = 1)
#define di() (INTCONbits.GIE = 0)

#endif /* PIC18_XC_H */
"""


def check_xc_h(model):
    intcon = {f.name for r in model.regs if "INTCON" in r.names for f in r.fields()}
    if "GIE" not in intcon:
        raise GenError("INTCON has no GIE bit, which ei()/di() in xc.h need")


# ---------------------------------------------------------------- pic18/sfr_map.h


CPP_PREAMBLE = """\
// PIC18F258 register map for the simulator: the same data as the firmware's
// p18f258.h.  Generated by toolchain/gen/gen_p18f258.py from gputils'
// {source}{build}.  Do not edit.
#pragma once

#include <cstdint>

namespace pic18 {{

inline constexpr std::uint16_t kDataSize = 0x{size:03X};  // bytes of data memory
inline constexpr std::uint16_t kSfrFirst = 0x{first:03X};  // lowest SFR address

// Every register name of p18f258.h; a 16-bit name is the address of its low byte.
namespace sfr {{
"""


def cpp_header(model, source):
    build = f" (build {model.build})" if model.build else ""
    out = [CPP_PREAMBLE.format(source=source, build=build, size=model.size,
                               first=model.regs[0].addr).rstrip("\n")]
    out += [f"inline constexpr std::uint16_t {n} = 0x{a:03X};" for n, a in model.sfr_names()]
    out += ["}  // namespace sfr", "",
            "// Bit positions; a multi-bit field X has its lsb as X and its width as X_width.",
            "namespace bits {"]
    for reg in (r for r in model.regs if r.groups):
        out += cpp_bits(reg)
    out += ["}  // namespace bits", ""]
    out += cpp_tables(model)
    out.append("}  // namespace pic18")
    return "\n".join(out) + "\n"


def cpp_bits(reg):
    out = [f"namespace {reg.names[0]} {{"]
    consts = []
    for f in reg.fields():
        out.append(f"inline constexpr std::uint8_t {f.name} = {f.lsb};")
        consts.append(f.name)
        if f.width > 1:
            out.append(f"inline constexpr std::uint8_t {f.name}_width = {f.width};")
            consts.append(f.name + "_width")
    if len(set(consts)) != len(consts):
        raise GenError(f"{reg.names[0]}: a bit name clashes with a field's X_width constant")
    out.append("}")
    out += [f"namespace {n} = {reg.names[0]};" for n in reg.names[1:]]
    return out


def cpp_tables(model):
    out = ["struct SfrInfo {", "    const char *name;", "    std::uint16_t addr;", "};",
           "// One entry per implemented SFR address, under the register's own name.",
           "inline constexpr SfrInfo kSfrTable[] = {"]
    out += [f'    {{"{r.names[0]}", 0x{r.addr:03X}}},' for r in model.regs]
    out += ["};", "",
            "struct AddrRange {", "    std::uint16_t first, last;", "};",
            "// Unimplemented addresses in SFR space (the .inc's __BADRAM), inclusive.",
            "inline constexpr AddrRange kUnimplemented[] = {"]
    out += [f"    {{0x{a:03X}, 0x{b:03X}}}," for a, b in model.unimplemented]
    out += ["};", "",
            "struct ConfigInfo {", "    const char *name;", "    std::uint32_t addr;", "};",
            "// Configuration registers, in program memory space.",
            "inline constexpr ConfigInfo kConfigRegs[] = {"]
    out += [f'    {{"{n}", 0x{a:06X}}},' for n, a in model.config]
    out += ["};", ""]
    return out


# ---------------------------------------------------------------- SDCC


SDCC_H = """\
/* PIC18F258 registers for SDCC's PIC16 port (the real part).
 * Generated by toolchain/gen/gen_p18f258.py from gputils' {source}{build}.
 * Do not edit.
 *
 * The 8-bit names of the host build's p18f258.h: NAME an __sfr at the
 * register's address, NAMEbits its bit-field union.  There are no 16-bit
 * names (TMR1 for TMR1L/TMR1H): SDCC has no 16-bit SFRs, a 2-byte object
 * would overlap the XH register in the linker, and SDCC would write its low
 * byte first where the timers need the high byte first.  Firmware for both
 * compilers writes XH, then XL.  Definitions: pic18f258.c, in
 * libdev18f258.lib. */
#ifndef __PIC18F258_H__
#define __PIC18F258_H__

"""


def sdcc_header(model, source):
    build = f" (build {model.build})" if model.build else ""
    out = [SDCC_H.format(source=source, build=build)] + sdcc_types(model) + [""]
    out += [f"extern {decl};" for decl in sdcc_declarations(model)]
    out += ["", "#endif /* __PIC18F258_H__ */"]
    return "\n".join(out) + "\n"


def sdcc_types(model):
    out = []
    for reg in (r for r in model.regs if r.groups):
        out.append("typedef union {")
        for group in reg.groups:
            for struct in pack(group):
                out += [line.replace("unsigned char", "unsigned") for line in c_struct(struct)]
        out.append(f"}} __{reg.names[0]}bits_t;")
    return out


def sdcc_declarations(model):
    """Every 8-bit name of the host header, in address order."""
    for reg in model.regs:
        for n in reg.names:
            yield f"__at(0x{reg.addr:04X}) __sfr {n}"
        for n in reg.names if reg.groups else []:
            yield f"__at(0x{reg.addr:04X}) volatile __{reg.names[0]}bits_t {n}bits"


def sdcc_library(model, source):
    out = [f"/* PIC18F258 SFR definitions for libdev18f258.lib; generated by",
           f" * toolchain/gen/gen_p18f258.py from gputils' {source}.  Do not edit. */",
           "#include <pic18f258.h>", ""]
    out += [f"{decl};" for decl in sdcc_declarations(model)]
    return "\n".join(out) + "\n" + SDCC_EEPROM


# libsdcc's generic-pointer routines reach data EEPROM through these names;
# the PIC18F258's EEPROM is 256 bytes (DS41171 section 7), so the 8-bit
# address versions serve.
SDCC_EEPROM = """
static void eeprom_entry_points(void) __naked
{
    __asm
""" + "".join(f"""        extern ___eeprom8_gptr{op}{n}
        global ___eeprom_gptr{op}{n}
___eeprom_gptr{op}{n}:
        goto ___eeprom8_gptr{op}{n}
""" for op in ("get", "put") for n in range(1, 5)) + """    __endasm;
}
"""


def generate_sdcc(inc_path, notes):
    model, source = read_model(inc_path, notes)
    return {"include": {"pic18f258.h": sdcc_header(model, source)},
            "lib": {"pic18f258.c": sdcc_library(model, source)}}


# ---------------------------------------------------------------- driver


def final_check(c_text, xc_text):
    """Whatever the model says, no bit-field member may be a macro name."""
    clash = set(MEMBER_RE.findall(c_text)) & set(DEFINE_RE.findall(c_text + xc_text))
    if clash:
        raise GenError(f"internal: bit-field members that are macros: {', '.join(sorted(clash))}")


def read_model(inc_path, notes):
    try:
        with open(inc_path, encoding="ascii", errors="replace") as f:
            text = f.read()
    except OSError as e:
        raise GenError(f"cannot read {inc_path}: {e.strerror}") from e
    source = os.path.basename(inc_path)
    inc = parse_inc(text, source)
    reserved = set(DEFINE_RE.findall(XC_H + C_PREAMBLE))
    return build_model(inc, reserved, notes), source


def generate(inc_path, notes):
    model, source = read_model(inc_path, notes)
    check_xc_h(model)
    c_text = c_header(model, source)
    final_check(c_text, XC_H)
    return {"p18f258.h": c_text, "xc.h": XC_H, "pic18/sfr_map.h": cpp_header(model, source)}


def write_outputs(out_dir, files):
    """All or nothing: each file goes in place by rename once all are rendered."""
    for rel, text in files.items():
        path = os.path.join(out_dir, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path + ".tmp", "w", encoding="ascii") as f:
            f.write(text)
        os.replace(path + ".tmp", path)


def main(argv):
    sdcc = argv[1:2] == ["--sdcc"]
    if len(argv) != (5 if sdcc else 3):
        print(f"usage: {PROG} P18F258_INC OUT_DIR\n"
              f"       {PROG} --sdcc P18F258_INC INCLUDE_DIR LIB_DIR", file=sys.stderr)
        return 2
    notes = []
    try:
        if sdcc:
            files = generate_sdcc(argv[2], notes)
            write_outputs(argv[3], files["include"])
            write_outputs(argv[4], files["lib"])
        else:
            write_outputs(argv[2], generate(argv[1], notes))
    except GenError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"{PROG}: error: cannot write {e.filename}: {e.strerror}", file=sys.stderr)
        return 1
    for note in notes:
        print(f"{PROG}: note: {note}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
