#!/usr/bin/env python3
"""The cost model against real PIC18 code: each kernel of tests/cost/kernels
is built twice, for the host with a cost profile (pic18-cc --profile P) and
for the real PIC18F258 with SDCC (pic18-cc --hex); the first runs in pic18sim,
the second in gpsim, and each side times the interval between the kernel's
two RB0 writes (kernel.h).  Prints kernel | real | estimate | error, then the
mean absolute and the worst error.

  cost_accuracy.py --pic18-cc CC --pic18sim SIM [--profile P] [--work DIR]
                   [--published] [--check DOC] KERNEL.c...

--published: compare with the figure a kernel's comment gives for the
profile ("published: xc8-pro 16 xc8-free 18", Tcy of the kernel's code
without the closing BCF) instead of building it with SDCC; kernels without
a figure for the profile are left out.

--check DOC: exit 1 unless the mean and worst errors are within the limits
that DOC states on a line "fidelity limits (PROFILE, SDCC): mean M %, worst
W %" ("PROFILE, published" with --published).
"""

import argparse
import concurrent.futures
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RUN_CYCLES = 300000  # every kernel ends long before this
TIMEOUT = 120        # seconds for any one tool run


class Failure(Exception):
    """A kernel that could not be built or timed; reported in one line."""


def run(cmd, what):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=TIMEOUT)
    except FileNotFoundError:
        raise Failure(f"{what}: {cmd[0]} not found")
    except subprocess.TimeoutExpired:
        raise Failure(f"{what}: {os.path.basename(cmd[0])} ran over {TIMEOUT} s")
    if p.returncode != 0:
        tail = (p.stderr or p.stdout).strip().splitlines()[-3:]
        raise Failure(f"{what}: {os.path.basename(cmd[0])} exited {p.returncode}: {' | '.join(tail)}")
    return p.stdout


def bracket(edges, what):
    """Cycles from RB0's first rise to its next fall."""
    rise = next((t for t, v in edges if v == 1), None)
    fall = next((t for t, v in edges if v == 0 and rise is not None and t > rise), None)
    if fall is None:
        raise Failure(f"{what}: RB0 did not rise and fall")
    return fall - rise


def vcd_edges(path):
    edges, now = [], 0
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("#"):
                now = int(line[1:])
            elif line in ("0!", "1!"):
                edges.append((now, int(line[0])))
    return edges


def estimate(args, kernel, work):
    name = os.path.splitext(os.path.basename(kernel))[0]
    so, vcd = os.path.join(work, name + ".so"), os.path.join(work, name + ".vcd")
    run([args.pic18_cc, "--profile", args.profile, "-I", HERE, "-o", so, kernel], f"{name} (host build)")
    run([args.pic18sim, so, "--cycles", str(RUN_CYCLES), "--vcd", vcd, "--trace", "RB0"], f"{name} (pic18sim)")
    return bracket(vcd_edges(vcd), f"{name} (pic18sim)")


# gpsim's log: an instruction line "0x<cycle> p18f258 <pc> <opcode> <insn>"
# followed by the writes it made, "Wrote: 0x<new> to <reg>(0x0F8A) was 0x<old>".
INSN_RE = re.compile(r"^0x([0-9A-Fa-f]+) p18f258 ")
LATB_RE = re.compile(r"Wrote: 0x([0-9A-Fa-f]+) to \S+\(0x0F8A\) was 0x([0-9A-Fa-f]+)")


def gpsim_edges(log):
    edges, cycle = [], None
    for line in log.replace("\0", "").splitlines():
        if m := INSN_RE.match(line):
            cycle = int(m[1], 16)
        elif (m := LATB_RE.search(line)) and cycle is not None:
            new, old = int(m[1], 16) & 1, int(m[2], 16) & 1
            if new != old:
                edges.append((cycle, new))
    return edges


def real(args, kernel, work):
    name = os.path.splitext(os.path.basename(kernel))[0]
    hexfile = os.path.join(work, name + ".hex")
    cod, log, script = (os.path.join(work, name + ext) for ext in (".cod", ".gpsim.log", ".stc"))
    run([args.pic18_cc, "--hex", "-I", HERE, "-o", hexfile, kernel], f"{name} (SDCC build)")
    with open(script, "w") as f:
        f.write(f"log w 0xf8a\nlog on {log}\nbreak c {RUN_CYCLES}\nrun\nlog off\nquit\n")
    if os.path.exists(log):
        os.remove(log)
    run(["gpsim", "-i", "-S", "disable", "-s", cod, "-c", script], f"{name} (gpsim)")
    if not os.path.exists(log):
        raise Failure(f"{name} (gpsim): no log written")
    with open(log, errors="replace") as f:
        return bracket(gpsim_edges(f.read()), f"{name} (gpsim)")


PUBLISHED_RE = re.compile(r"published:((?:\s+[\w.-]+\s+[\d.]+)+)")


def published(kernel, profile):
    with open(kernel) as f:
        m = PUBLISHED_RE.search(f.read())
    figures = m[1].split() if m else []
    table = dict(zip(figures[::2], figures[1::2]))
    return float(table[profile]) if profile in table else None


def measure(args, kernel):
    work = os.path.join(args.work, args.profile)
    os.makedirs(work, exist_ok=True)
    if args.published:
        # The published figure is the code alone; the interval has the BCF too.
        return published(kernel, args.profile), estimate(args, kernel, work) - 1
    return real(args, kernel, work), estimate(args, kernel, work)


def limits(doc, profile, published_mode):
    kind = "published" if published_mode else "SDCC"
    pattern = re.compile(rf"fidelity limits \({re.escape(profile)}, {kind}\): mean ([\d.]+) %, worst ([\d.]+) %")
    with open(doc) as f:
        for line in f:
            if m := pattern.search(line):
                return float(m[1]), float(m[2])
    raise Failure(f"{doc}: no line 'fidelity limits ({profile}, {kind}): mean M %, worst W %'")


def tool_arguments(ap):
    """The options cost_accuracy.py and cost_fit.py share."""
    ap.add_argument("--pic18-cc", required=True)
    ap.add_argument("--pic18sim", required=True)
    ap.add_argument("--profile", default="sdcc")
    ap.add_argument("--work", default="cost-work")
    ap.add_argument("kernels", nargs="+")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    tool_arguments(ap)
    ap.add_argument("--published", action="store_true")
    ap.add_argument("--check", metavar="DOC")
    args = ap.parse_args()
    if args.published:
        args.kernels = [k for k in args.kernels if published(k, args.profile) is not None]
        if not args.kernels:
            print(f"cost-accuracy: error: no kernel has a published figure for {args.profile}", file=sys.stderr)
            return 1
    try:
        bounds = limits(args.check, args.profile, args.published) if args.check else None
        with concurrent.futures.ThreadPoolExecutor(os.cpu_count() or 1) as pool:
            results = list(pool.map(lambda k: measure(args, k), args.kernels))
    except Failure as e:
        print(f"cost-accuracy: error: {e}", file=sys.stderr)
        return 1

    truth_name = "published" if args.published else "real SDCC"
    print(f"{'kernel':<16} {truth_name:>9} {'estimate':>9} {'error':>8}   (Tcy, profile {args.profile})")
    errors = []
    for kernel, (truth, guess) in zip(args.kernels, results):
        name = os.path.splitext(os.path.basename(kernel))[0]
        err = 100.0 * (guess - truth) / truth
        errors.append(abs(err))
        print(f"{name:<16} {truth:>9g} {guess:>9} {err:>+7.1f}%")
    mean, worst = sum(errors) / len(errors), max(errors)
    # The empty kernel times the bracket alone: the two sides must agree on it
    # exactly, or the harness, not the model, is off.
    for kernel, (truth, guess) in zip(args.kernels, results):
        if os.path.basename(kernel) == "empty.c" and truth != guess:
            print(f"cost-accuracy: error: the empty kernel reads {truth} Tcy on the part and {guess} "
                  f"in pic18sim: the pin bracket is not timed alike", file=sys.stderr)
            return 1
    print(f"{len(errors)} kernels: mean absolute error {mean:.1f} %, worst {worst:.1f} %")
    if bounds:
        ok = mean <= bounds[0] and worst <= bounds[1]
        print(f"limits: mean {bounds[0]} %, worst {bounds[1]} %: {'within' if ok else 'EXCEEDED'}")
        return 0 if ok else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
