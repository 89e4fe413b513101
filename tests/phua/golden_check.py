#!/usr/bin/env python3
"""The robot's outputs compared with digests recorded before a change that
must not alter them (golden.sha256): phua-sim's JSON summary, VCD and
candump log with traffic (babbling nodes, arbitration with the units),
scope --board robot's table and VCD (the stand-in polling every 20 ms), and
one slave board's over 6 s (scope --board slave: calibration, then a move
under the stand-in's actuation, whose table and VCD follow the A/D's codes).
Wall-clock figures, the pty's path, the build's folder in firmware paths
and the cycles spin fast-forward skipped (a cost of the host, which moves
with the lock-step windows; the results are those of a run without it) are
dropped first.

    golden_check.py check  PHUA_SIM SCOPE GOLDEN [THREADS]
    golden_check.py record PHUA_SIM SCOPE GOLDEN

THREADS (default 1) is both programs' --threads: the digests are the same
for any number of threads (decisions J1).
"""
import hashlib
import json
import os
import re
import subprocess
import sys
import tempfile

PHUA_FAULTS = ["babble:node=0:id=0x7FF:from=10ms:to=30ms", "babble:node=4:id=0x050:data=11:from=400ms:to=420ms"]


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, timeout=600)
    if r.returncode != 0:
        print(f"FAIL: {cmd[0]} exit {r.returncode}: {r.stderr.decode(errors='replace')}")
        sys.exit(1)
    return r.stdout


def phua_outputs(sim, tmp, threads):
    vcd, log = os.path.join(tmp, "phua.vcd"), os.path.join(tmp, "phua.log")
    args = [sim, "--threads", threads, "--pace", "0", "--seconds", "1", "--json", "--vcd", vcd, "--trace", "master.RC6,scu0.RC0,scu7.RC2",
            "--can-log", log]
    for f in PHUA_FAULTS:
        args += ["--can-fault", f]
    j = json.loads(run(args))
    for k in ("wall_seconds", "real_time_factor"):
        j.pop(k)
    j["master"]["pty"].pop("path")
    j["can_bus"].pop("log")
    return {"phua.json": json.dumps(j, sort_keys=True).encode(), "phua.vcd": open(vcd, "rb").read(),
            "phua.log": open(log, "rb").read()}


def normal_table(table):
    """Without the host's figures, and the firmware named without the build's folder."""
    table = re.sub(rb"[^\n]*(wall time|spin fast-forward skipped)[^\n]*\n", b"", table)
    return re.sub(rb"firmware \S*/([^/\s]+\.so)", rb"firmware \1", table)


def scope_outputs(scope, tmp, threads):
    vcd = os.path.join(tmp, "scope.vcd")
    table = normal_table(run([scope, "--threads", threads, "--board", "robot", "--seconds", "1", "--vcd", vcd]))
    return {"scope.txt": table, "scope.vcd": open(vcd, "rb").read()}


def slave_outputs(scope, tmp):
    vcd = os.path.join(tmp, "slave.vcd")
    table = normal_table(run([scope, "--board", "slave", "--seconds", "6", "--vcd", vcd]))
    return {"slave.txt": table, "slave.vcd": open(vcd, "rb").read()}


def digests(sim, scope, threads):
    with tempfile.TemporaryDirectory() as tmp:
        out = phua_outputs(sim, tmp, threads) | scope_outputs(scope, tmp, threads) | slave_outputs(scope, tmp)
    if out["phua.log"].count(b"\n") < 500 or out["scope.vcd"].count(b"\n#") < 50:
        print("FAIL: too little traffic to compare")
        sys.exit(1)
    return {k: hashlib.sha256(v).hexdigest() for k, v in sorted(out.items())}


if __name__ == "__main__":
    mode, sim, scope, golden = sys.argv[1:5]
    threads = sys.argv[5] if len(sys.argv) > 5 else "1"
    got = digests(sim, scope, threads)
    if mode == "record":
        with open(golden, "w") as f:
            f.writelines(f"{v}  {k}\n" for k, v in got.items())
        sys.exit(0)
    want = dict(reversed(line.split()) for line in open(golden))
    bad = [k for k in got if got[k] != want.get(k)]
    if bad:
        print("FAIL: differ from the recorded outputs: " + ", ".join(bad))
        sys.exit(1)
    print("ok: " + ", ".join(got) + f" as recorded, on {threads} thread(s)")
