#!/usr/bin/env python3
"""Builds a firmware (the slave's, the master's) for the real PIC18F258 with SDCC
and checks it.

usage: check_hex_build.py PIC18_CC OUTPUT.hex [pic18-cc options and sources...]

Runs `PIC18_CC --hex --size -o OUTPUT.hex ...` and fails (never skips: no
SDCC is a failure too) unless it succeeds, its --size report puts program
memory within the part's 32768 bytes and RAM within its 1536, the .hex is a
well-formed Intel HEX file whose program bytes all lie below 0x8000 and
which carries the configuration words both programs set (Slave.c,
Master.c), and the .cod (gpsim's symbols) and .map exist beside it.
"""
import os
import re
import subprocess
import sys

PROGRAM_BYTES = 32768
RAM_BYTES = 1536
# Addresses outside program memory that a .hex may carry: the ID locations
# (0x200000..7) and the configuration words (0x300000..0x30000D).
EXTRA_RANGES = [(0x200000, 0x200008), (0x300000, 0x30000E)]
# Slave.c's and Master.c's #pragma config OSC = HSPLL, WDT = OFF, LVP = OFF,
# as the datasheet's configuration registers encode it: CONFIG1H OSCSEN (bit 5) 1
# = switch-over off, FOSC2:0 110 = HS with the 4x PLL; CONFIG2H WDTPS2:0
# 111 (reset value), WDTEN 0; CONFIG4L DEBUG 1 = off, LVP 0, STVREN 1.
CONFIG_WORDS = {0x300001: 0x26, 0x300003: 0x0E, 0x300006: 0x81}


def fail(message):
    print(f"check_hex_build: FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def hex_addresses(path):
    """The bytes an Intel HEX file writes, by address; checks every checksum."""
    base = 0
    addresses = {}
    ended = False
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            if ended:
                fail(f"{path}:{number}: a record after the end-of-file record")
            if not line.startswith(":"):
                fail(f"{path}:{number}: not an Intel HEX record: {line!r}")
            raw = bytes.fromhex(line[1:])
            if len(raw) < 5 or len(raw) != raw[0] + 5:
                fail(f"{path}:{number}: record length does not match its byte count")
            if sum(raw) & 0xFF:
                fail(f"{path}:{number}: bad checksum")
            count, offset, kind, data = raw[0], raw[1] << 8 | raw[2], raw[3], raw[4:-1]
            if kind == 0x00:
                addresses.update((base + offset + i, data[i]) for i in range(count))
            elif kind == 0x01:
                ended = True
            elif kind == 0x04:
                base = (data[0] << 8 | data[1]) << 16
            elif kind == 0x02:
                base = (data[0] << 8 | data[1]) << 4
            else:
                fail(f"{path}:{number}: unexpected record type {kind:#04x}")
    if not ended:
        fail(f"{path}: no end-of-file record")
    return addresses


def main():
    if len(sys.argv) < 4:
        fail("usage: check_hex_build.py PIC18_CC OUTPUT.hex [options] SOURCES...")
    cc, output, args = sys.argv[1], sys.argv[2], sys.argv[3:]
    if not output.endswith(".hex"):
        fail("the output must end in .hex")
    stem = output[: -len(".hex")]
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    for path in (output, stem + ".cod", stem + ".map"):
        if os.path.exists(path):
            os.remove(path)

    command = [cc, "--hex", "--size", "-o", output] + args
    print(" ".join(command))
    run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    sys.stdout.write(run.stdout)
    sys.stderr.write(run.stderr)
    if run.returncode != 0:
        fail(f"pic18-cc --hex exited with {run.returncode}")

    program = re.search(r"^program memory: (\d+) of (\d+) bytes", run.stdout, re.M)
    ram = re.search(r"^RAM: (\d+) of (\d+) bytes", run.stdout, re.M)
    if not program or not ram:
        fail("no program memory and RAM figures in the --size output")
    used_program, used_ram = int(program.group(1)), int(ram.group(1))
    if int(program.group(2)) != PROGRAM_BYTES or int(ram.group(2)) != RAM_BYTES:
        fail("--size does not report the PIC18F258's 32768 bytes of program memory and 1536 of RAM")
    if not 0 < used_program <= PROGRAM_BYTES:
        fail(f"program memory {used_program} bytes: not within 1..{PROGRAM_BYTES}")
    if not 0 < used_ram <= RAM_BYTES:
        fail(f"RAM {used_ram} bytes: not within 1..{RAM_BYTES}")

    for path in (output, stem + ".cod", stem + ".map"):
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            fail(f"{path} is missing or empty")
    addresses = hex_addresses(output)
    code = [a for a in addresses if a < 0x200000]
    if not code:
        fail(f"{output} holds no program bytes")
    if max(code) >= PROGRAM_BYTES:
        fail(f"{output} writes program memory at {max(code):#06x}, past the part's {PROGRAM_BYTES} bytes")
    stray = [a for a in addresses if a >= 0x200000 and not any(lo <= a < hi for lo, hi in EXTRA_RANGES)]
    if stray:
        fail(f"{output} writes {stray[0]:#08x}, outside program memory, ID and configuration words")
    for address, value in CONFIG_WORDS.items():
        if addresses.get(address) != value:
            fail(f"{output}: configuration byte {address:#08x} is {addresses.get(address)}, not {value:#04x}")
    if len(code) > used_program:
        fail(f"{output} holds {len(code)} program bytes, more than --size's {used_program}")
    print(f"check_hex_build: OK: program memory {used_program} of {PROGRAM_BYTES} bytes "
          f"(.hex: {len(code)} bytes up to {max(code):#06x}), RAM {used_ram} of {RAM_BYTES} bytes")


if __name__ == "__main__":
    main()
