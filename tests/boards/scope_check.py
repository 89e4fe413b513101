#!/usr/bin/env python3
"""End-to-end checks of apps/scope.  Usage: scope_check.py CHECK SCOPE [ARGS...]
  help                      --help lists every option and signal name
  table FW PERIOD_TCY       three PWM rows each of period and width, periods PERIOD_TCY
  png FW                    the PNG decodes (zlib, struct): chunk CRCs, size, both trace colours, text
  vcd FW                    wires for pins, reals for analog signals
  deterministic FW [BOARD SECONDS]  two runs, and one without spin fast-forward, give the same
                            outputs (default: the silent board for 0.1 s)
  slave                     the slave firmware on the default board: 20 ms periods, 1-2 ms pulses
  robot                     the slave firmware on eight units: 8 x 3 channels at 20 ms, every unit answering
  robot-unit0 SECONDS        unit 0 of the robot gives the lone slave board's table to the Tcy
  window FW                 --from/--to: the VCD spans the window only, the table the whole run"""
import os
import re
import struct
import subprocess
import sys
import tempfile
import zlib

SILENT = ["--board", "slave-silent"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        fail(f"{cmd}: exit {r.returncode}: {r.stderr}")
    return r.stdout


def rows(out):
    """{(channel, kind): [count, min us, mean us, max us, jitter us, min, mean, max, jitter Tcy]}"""
    table = {}
    for line in out.splitlines():
        m = re.match(r"((?:u\d\.)?servo\d) +(RC\d) +(period|width) +(.*)$", line)
        if m:
            table[(m.group(1), m.group(3))] = [float(v) for v in m.group(4).split()]
    return table


def help_lists_everything(scope):
    out = run([scope, "--help"])
    for word in ("--board", "--seconds", "--from", "--to", "robot", "u3.RC0", "--vcd", "--png", "--trace", "--firmware", "--scu", "--no-spin-ff", "--pace",
                 "--help", "slave-silent", "RA0-RA5", "AN0", "servo0", "FL", "FR", "RL", "RR", "jitter"):
        if word not in out:
            fail(f"--help does not mention {word}")
    print("ok: --help lists every option and signal")


def table_has_three_channels(scope, fw, period):
    out = run([scope, *SILENT, "--firmware", fw, "--seconds", "0.2"])
    t = rows(out)
    for ch in ("servo0", "servo1", "servo2"):
        p, w = t.get((ch, "period")), t.get((ch, "width"))
        if not p or not w:
            fail(f"no rows for {ch}:\n{out}")
        if p[0] < 8 or p[5] != float(period) or p[7] != float(period) or p[8] != 0:
            fail(f"{ch} period row {p}, wanted {period} Tcy without jitter")
        if abs(p[2] - float(period) / 10) > 1e-3:
            fail(f"{ch} period {p[2]} us is not {period} Tcy at 100 ns")
        if not 1000 <= w[2] <= 2100:
            fail(f"{ch} pulse width {w[2]} us is not 1-2 ms")
    print(f"ok: three channels, period {period} Tcy")


def png_chunks(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("no PNG signature")
    at, chunks = 8, []
    while at < len(data):
        n, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + n]
        (crc,) = struct.unpack(">I", data[at + 8 + n:at + 12 + n])
        if crc != zlib.crc32(kind + body):
            fail(f"bad CRC in {kind}")
        chunks.append((kind, body))
        at += 12 + n
    return chunks


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else b if pb <= pc else c


def unfilter(raw, w, h, bpp):
    """The pixel rows of an inflated IDAT stream (PNG specification, 9: filters
    0 to 4, each byte predicted from the left, above and upper-left bytes)."""
    stride, rows, prev = w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if kind > 4:
            fail(f"row {y} has filter type {kind}")
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            line[i] = (line[i] + (0, a, b, (a + b) // 2, paeth(a, b, c))[kind]) & 0xFF
        rows.append(bytes(line))
        prev = line
    return rows


DIGITAL, ANALOG = (20, 60, 170), (200, 40, 30)  # apps/scope/plot.h


def png_decodes(scope, fw):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "s.png")
        run([scope, *SILENT, "--firmware", fw, "--seconds", "0.1", "--png", path, "--trace", "RC0,RC1,servo0"])
        data = open(path, "rb").read()
    chunks = png_chunks(data)
    kinds = [k for k, _ in chunks]
    if kinds[0] != b"IHDR" or kinds[-1] != b"IEND" or b"IDAT" not in kinds:
        fail(f"chunks {kinds}")
    w, h, depth, ctype = struct.unpack(">IIBB", chunks[0][1][:10])
    raw = zlib.decompress(b"".join(body for k, body in chunks if k == b"IDAT"))
    # 100 px of names, 1000 columns, 16 px margin; title 20, lanes 28 + 28 + 72, axis 30.
    if (w, h, depth, ctype) != (1116, 178, 8, 2) or len(raw) != h * (3 * w + 1):
        fail(f"{w}x{h} depth {depth} type {ctype}: {len(raw)} bytes of rows")
    rows = unfilter(raw, w, h, 3)
    colours = {r[i:i + 3] for r in rows for i in range(0, len(r), 3)}
    # The names left of the lanes are black text, anti-aliased.
    dark = sum(1 for r in rows for i in range(0, 3 * 94, 3) if max(r[i:i + 3]) < 100)
    if bytes(DIGITAL) not in colours or bytes(ANALOG) not in colours or dark < 100:
        fail(f"{len(colours)} colours, {dark} dark pixels of names: text, digital or analog trace missing")
    print(f"ok: {w}x{h} PNG of {len(data)} bytes decodes, {len(colours)} colours, {dark} dark pixels of names")


def vcd_declares(scope, fw):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "s.vcd")
        run([scope, *SILENT, "--firmware", fw, "--seconds", "0.05", "--vcd", path, "--trace", "RC0,RB0,AN0,FL"])
        text = open(path).read()
    for decl in ("$var wire 1 ! RC0 $end", "$var wire 1 \" RB0 $end", "$var real 64 # AN0 $end",
                 "$var real 64 $ FL $end", "$timescale 100 ns $end"):
        if decl not in text:
            fail(f"VCD lacks {decl!r}")
    if not re.search(r"^r1\.\d+ #$", text, re.M):
        fail("no AN0 value near the servo line's 1..2 V")
    print(f"ok: VCD of {len(text)} bytes declares wires and reals")


def outputs(scope, args, tmp, tag, extra):
    vcd, png = os.path.join(tmp, tag + ".vcd"), os.path.join(tmp, tag + ".png")
    out = run([scope, *args, "--vcd", vcd, "--png", png, *extra])
    # Wall time and the share fast-forward skipped are the only lines that may differ.
    out = "\n".join(l for l in out.splitlines()
                    if not l.startswith("wall time") and "spin fast-forward skipped" not in l)
    return open(vcd, "rb").read(), open(png, "rb").read(), out


def deterministic(scope, fw, board="slave-silent", seconds="0.1"):
    args = ["--board", board, "--firmware", fw, "--seconds", seconds]
    with tempfile.TemporaryDirectory() as tmp:
        a = outputs(scope, args, tmp, "a", [])
        b = outputs(scope, args, tmp, "b", [])
        c = outputs(scope, args, tmp, "c", ["--no-spin-ff"])
        d = outputs(scope, args, tmp, "d", ["--pace", "4"])
    if a != b:
        fail("two runs gave different outputs")
    if a != c:
        fail("--no-spin-ff gave different outputs")
    if a != d:
        fail("--pace gave different outputs")
    print(f"ok: identical VCD ({len(a[0])} bytes), PNG ({len(a[1])} bytes) and table")


def slave_default_board(scope):
    out = run([scope, "--seconds", "0.5"])
    t = rows(out)
    for ch in ("servo0", "servo1", "servo2"):
        p, w = t.get((ch, "period")), t.get((ch, "width"))
        if not p or not w or p[0] < 20:
            fail(f"{ch}: too few periods:\n{out}")
        # 20 ms at Tcy 100 ns, every one; the master's 0 degrees (d = 90) is
        # 9 960 + 56 x 90 = 15 000 Tcy (docs/slave-firmware.md F4).
        if p[5] != 200000 or p[7] != 200000:
            fail(f"{ch} periods {p[5]:.0f}..{p[7]:.0f} Tcy, wanted 200000 exactly:\n{out}")
        if w[5] != 15000 or w[7] != 15000:
            fail(f"{ch} pulse widths {w[5]:.0f}..{w[7]:.0f} Tcy, wanted 15000 (0 degrees) exactly:\n{out}")
    print("ok: the slave firmware's three channels at 200000 Tcy, 15000 Tcy wide")
    print(out)


def robot(scope):
    out = run([scope, "--board", "robot", "--seconds", "0.5"])
    t = rows(out)
    if len(t) != 8 * 3 * 2:
        fail(f"{len(t)} rows, wanted 8 units x 3 channels x (period, width):\n{out}")
    for u in range(8):
        for ch in range(3):
            p, w = t[(f"u{u}.servo{ch}", "period")], t[(f"u{u}.servo{ch}", "width")]
            if p[0] < 20 or p[5] != 200000 or p[7] != 200000:
                fail(f"u{u}.servo{ch} periods {p}, wanted 200000 Tcy exactly:\n{out}")
            if not (900 <= w[1] and w[3] <= 2100):
                fail(f"u{u}.servo{ch} pulse widths {w[1]}..{w[3]} us outside 1-2 ms:\n{out}")
        if not re.search(rf"^u{u} last sensor packet 0: positions", out, re.M):
            fail(f"unit {u} never answered:\n{out}")
        if f"slave{u}  firmware" not in out:
            fail(f"no MCU summary of slave{u}:\n{out}")
    m = re.search(r"sent (\d+) actuation packets; received (\d+) sensor packets 0, \d+ sensor packets 1, 0 other", out)
    if not m or int(m.group(1)) != 24 * 8 or int(m.group(2)) != int(m.group(1)):
        fail(f"master traffic, wanted 24 periods x 8 units each answered:\n{out}")
    bus = re.search(r"^CAN bus: (\d+) frames, \d+ bits, bus load ([\d.]+)%; errors seen by the units 0$", out, re.M)
    if not bus or int(bus.group(1)) != 2 * 24 * 8 or not 1 < float(bus.group(2)) < 50:
        fail(f"bus figures:\n{out}")
    if not re.search(r"^in short: 24 of 24 PWM channels pulsing: periods 200000\.\.200000 Tcy \(worst jitter 0 Tcy\)",
                     out, re.M):
        fail(f"no summary line of 24 exact channels:\n{out}")
    if not re.search(r"^  units: 8 of 8 answered, 0 calibrated, 0 with deadlineError, 0 with a CAN error$", out, re.M):
        fail(f"the units' summary line, wanted 8 answering and still calibrating at 0.5 s:\n{out}")
    if not re.search(r"^  interrupts: 0 lost;", out, re.M):
        fail(f"lost interrupts:\n{out}")
    print("ok: eight units, 3 channels each at 200000 Tcy, every unit answered")
    print(out)


def robot_unit0_is_the_slave_board(scope, seconds):
    robot = rows(run([scope, "--board", "robot", "--seconds", seconds]))
    slave = rows(run([scope, "--seconds", seconds]))
    for ch in ("servo0", "servo1", "servo2"):
        for kind in ("period", "width"):
            if robot[(f"u0.{ch}", kind)] != slave[(ch, kind)]:
                fail(f"u0.{ch} {kind} {robot[(f'u0.{ch}', kind)]} differs from the slave board's {slave[(ch, kind)]}")
    print(f"ok: the robot's unit 0 matches the lone slave board over {seconds} s")


def window(scope, fw):
    with tempfile.TemporaryDirectory() as tmp:
        vcd, png = os.path.join(tmp, "w.vcd"), os.path.join(tmp, "w.png")
        out = run([scope, *SILENT, "--firmware", fw, "--seconds", "0.2", "--from", "0.1", "--to", "0.125",
                   "--vcd", vcd, "--png", png, "--trace", "RC0,servo0"])
        text = open(vcd).read()
        png_chunks(open(png, "rb").read())
    stamps = [int(s) for s in re.findall(r"^#(\d+)$", text, re.M)]
    if stamps[0] != 1000000 or stamps[-1] != 1250000 or sorted(stamps) != stamps:
        fail(f"VCD times {stamps[:3]}..{stamps[-3:]}, wanted 1000000..1250000")
    rises = re.findall(r"^1!$", text, re.M)
    if len(rises) != 2:
        fail(f"{len(rises)} RC0 rises in 25 ms, wanted 2")
    if "window 1000000..1250000 Tcy (0.1 s to 0.125 s)" not in out:
        fail(f"no window line:\n{out}")
    if rows(out)[("servo0", "period")][0] < 8:
        fail(f"the table does not cover the whole run:\n{out}")
    print(f"ok: VCD from #{stamps[0]} to #{stamps[-1]}, table over the whole run")


def firmware_fault(scope, fw):
    """A slave firmware that faults (tests/cli/fw/fault.c: a division by
    zero after 20 Timer0 toggles of 256 Tcy, so after 5120 Tcy): exit 1, one
    line naming the unit, the cycle and the fault, and the table and the VCD
    still written up to it."""
    with tempfile.TemporaryDirectory() as tmp:
        vcd = os.path.join(tmp, "f.vcd")
        r = subprocess.run([scope, "--firmware", fw, "--seconds", "0.01", "--vcd", vcd, "--trace", "RC0"],
                           capture_output=True, text=True, timeout=600)
        m = re.fullmatch(r"scope: slave: firmware fault at cycle (\d+): integer division by zero.*\n", r.stderr)
        if r.returncode != 1 or not m:
            fail(f"exit {r.returncode}, stderr {r.stderr!r}")
        cycle = int(m.group(1))
        if cycle < 5120 or f"simulated {cycle} Tcy" not in r.stdout:
            fail(f"fault at {cycle}; the table says {r.stdout[:300]!r}")
        with open(vcd) as f:
            times = [int(line[1:]) for line in f if line.startswith("#")]
        if not times or max(times) > cycle:
            fail(f"VCD times {times[:3]}..{times[-3:]} past the fault at {cycle}")
    print("ok:", r.stderr.strip())


def main():
    check, scope, args = sys.argv[1], sys.argv[2], sys.argv[3:]
    checks = {"help": help_lists_everything, "table": table_has_three_channels, "png": png_decodes,
              "vcd": vcd_declares, "deterministic": deterministic, "slave": slave_default_board, "robot": robot,
              "robot-unit0": robot_unit0_is_the_slave_board, "window": window, "fault": firmware_fault}
    if check not in checks:
        fail(f"unknown check {check}")
    checks[check](scope, *args)


if __name__ == "__main__":
    main()
