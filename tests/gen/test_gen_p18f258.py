#!/usr/bin/env python3
"""gen_p18f258.py off the happy path, and the header's contract with the pass.

Usage: test_gen_p18f258.py --gen GEN_SCRIPT --inc P18F258_INC [--clang CLANG]
The clang tests are skipped without --clang.
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile
import unittest

ARGS = None


def run_gen(inc_path, out_dir):
    return subprocess.run([sys.executable, ARGS.gen, inc_path, out_dir],
                          capture_output=True, text=True, check=False)


def real_inc():
    with open(ARGS.inc, encoding="ascii", errors="replace") as f:
        return f.read()


def with_bit(text, section, line):
    """The .inc with one more bit definition at the top of a bit section."""
    header = re.search(rf"^;-+ {section} Bits -*\n", text, re.M)
    return text[:header.end()] + line + "\n" + text[header.end():]


class Workdir(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.dir = self._tmp.name
        self.out = os.path.join(self.dir, "out")

    def tearDown(self):
        self._tmp.cleanup()

    def gen_text(self, text):
        path = os.path.join(self.dir, "p18f258.inc")
        with open(path, "w", encoding="ascii") as f:
            f.write(text)
        return run_gen(path, self.out)

    def read_out(self, name):
        with open(os.path.join(self.out, name), encoding="ascii") as f:
            return f.read()


class BadInput(Workdir):
    def assert_one_line_error(self, result, needle):
        self.assertEqual(result.returncode, 1)
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertRegex(lines[0], r"^gen_p18f258\.py: error: ")
        self.assertIn(needle, lines[0])
        self.assertFalse(os.path.exists(self.out), "nothing is written on error")

    def test_missing_file(self):
        self.assert_one_line_error(run_gen(os.path.join(self.dir, "none.inc"), self.out),
                                   "cannot read")

    def test_not_an_inc(self):
        self.assert_one_line_error(self.gen_text("hello\n\x00\x01binary\n"),
                                   "not a gputils PIC18 header")

    def test_truncated(self):
        text = real_inc()
        self.assert_one_line_error(self.gen_text(text[:text.index(";----- RXF0SIDH Bits")]),
                                   "no bit sections")

    def test_garbled_register_line(self):
        text = real_inc().replace("TMR0L            EQU  H'0FD6'", "TMR0L EQU 0FD6")
        self.assert_one_line_error(self.gen_text(text), "not a register definition")

    def test_bit_out_of_range(self):
        self.assert_one_line_error(self.gen_text(with_bit(real_inc(), "STATUS", "XX EQU H'0008'")),
                                   "not a bit definition")

    def test_bit_named_like_a_register(self):
        self.assert_one_line_error(self.gen_text(with_bit(real_inc(), "STATUS", "TMR2 EQU H'0005'")),
                                   "TMR2")


class Collisions(Workdir):
    def test_alias_gives_way_to_a_bit(self):
        result = self.gen_text(with_bit(real_inc(), "STATUS", "PC EQU H'0005'"))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("register alias PC dropped", result.stderr)
        header = self.read_out("p18f258.h")
        self.assertNotRegex(header, r"#define PC ")
        self.assertRegex(header, r"unsigned char PC +:1;")

    def test_16bit_name_gives_way_to_a_bit(self):
        result = self.gen_text(with_bit(real_inc(), "STATUS", "TMR1 EQU H'0005'"))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("16-bit name TMR1 dropped", result.stderr)
        self.assertNotRegex(self.read_out("p18f258.h"), r"#define TMR1 ")


class Generated(Workdir):
    def setUp(self):
        super().setUp()
        result = run_gen(ARGS.inc, self.out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.header = self.read_out("p18f258.h")

    def test_no_macro_is_a_bit_name(self):
        defines = set(re.findall(r"^#define (\w+)", self.header + self.read_out("xc.h"), re.M))
        members = set(re.findall(r"^\s+unsigned char (\w+)\s*:", self.header, re.M))
        self.assertIn("TMR0IF", members)
        self.assertEqual(defines & members, set())

    def test_every_bits_type_is_asserted_one_byte(self):
        types = re.findall(r"^} (\w+bits_t);", self.header, re.M)
        asserted = re.findall(r"^_Static_assert\(sizeof\((\w+)\) == 1", self.header, re.M)
        self.assertGreater(len(types), 50)
        self.assertEqual(types, asserted)

    def test_deterministic(self):
        again = os.path.join(self.dir, "again")
        self.assertEqual(run_gen(ARGS.inc, again).returncode, 0)
        for name in ("p18f258.h", "xc.h", "pic18/sfr_map.h"):
            with open(os.path.join(again, name), encoding="ascii") as f:
                self.assertEqual(f.read(), self.read_out(name), name)


class WithClang(Workdir):
    """What the LLVM pass relies on, as clang compiles it."""

    def setUp(self):
        if not ARGS.clang:
            self.skipTest("needs --clang")
        super().setUp()
        self.assertEqual(run_gen(ARGS.inc, self.out).returncode, 0)

    def clang(self, source, *flags):
        return subprocess.run([ARGS.clang, "-x", "c", "-std=c11", "-I", self.out, *flags, "-"],
                              input=source, capture_output=True, text=True, check=False)

    def test_interrupt_annotations(self):
        source = ("#include <xc.h>\n"
                  "void __interrupt(high_priority) hi(void) {}\n"
                  "void __interrupt(low_priority) lo(void) {}\n"
                  "void __interrupt() any(void) {}\n")
        result = self.clang(source, "-S", "-emit-llvm", "-o", "-")
        self.assertEqual(result.returncode, 0, result.stderr)
        for annotation in ("high_priority", "low_priority", ""):
            self.assertIn(f'c"pic18.interrupt.{annotation}\\00"', result.stdout)

    def test_sfr_accesses_are_volatile_at_constant_addresses(self):
        source = "#include <xc.h>\nvoid f(void) { INTCONbits.TMR0IF = 0; TMR1 = 1; FSR0 = 2; }\n"
        result = self.clang(source, "-O1", "-S", "-emit-llvm", "-o", "-")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertRegex(result.stdout, r"store volatile i8 .*@__pic18_sfr, i64 0, i64 4082\)")
        self.assertRegex(result.stdout, r"store volatile i16 1, .*@__pic18_sfr, i64 0, i64 4046\)")
        self.assertRegex(result.stdout, r"store volatile i16 2, .*i64 4073\) to i16\*\), align 1")

    def test_delays_need_xtal_freq(self):
        result = self.clang("#include <xc.h>\nvoid f(void) { __delay_ms(1); }\n", "-fsyntax-only")
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("_XTAL_FREQ", result.stderr)

    def test_headers_are_warning_free(self):
        source = "#define _XTAL_FREQ 40000000\n#include <xc.h>\nint main(void) { ei(); return TMR0L; }\n"
        result = self.clang(source, "-Wall", "-Wextra", "-Werror", "-fsyntax-only")
        self.assertEqual(result.returncode, 0, result.stderr)


def parse_args():
    parser = argparse.ArgumentParser()
    parser.add_argument("--gen", required=True)
    parser.add_argument("--inc", required=True)
    parser.add_argument("--clang")
    args, rest = parser.parse_known_args()
    return args, [sys.argv[0]] + rest


if __name__ == "__main__":
    ARGS, argv = parse_args()
    unittest.main(argv=argv)
