#!/usr/bin/env python3
"""Calibrates a cost profile on the kernels of tests/cost: finds how many
times each kernel uses each table key, then the integer key values that bring
the estimates closest to the real cycles measured in gpsim.

  cost_fit.py --pic18-cc CC --pic18sim SIM --cost-dir DIR [--profile P]
              [--work DIR] [--keys K1,K2,...] [--holdout] [--reuse] KERNEL.c...

Counting: a kernel's estimate is linear in the table's values, so with every
key at 1 except three probed keys at 1 + 10^6, 1 + 10^3 and 2, the extra
cycles spell out the three counts in base 1000 (no kernel uses one key 1000
times).  Fitting: coordinate descent over the keys given by --keys (default:
every base key some kernel uses), each value searched from the xc8-pro
profile's (the cost of the best code: SDCC's cannot be cheaper) to 4 x the
profile's value + 8, minimising the mean absolute relative error plus twice
the mean of what exceeds 20 % (so that no kernel is left far off for a
better mean); ties keep the profile's value.  Prints the fitted table lines
and the error before and after.  --holdout fits on every other kernel and
reports the error on the rest, to show how much of the fit is learnt from the
kernels it is judged on.  --reuse takes the counts and real cycles of the
last run from the work directory (fit.json) instead of measuring again.
"""

import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cost_accuracy as acc  # noqa: E402

BIG_CYCLES = 2 * 10**9  # the probes reach a few 10^8 cycles
LINE_RE = re.compile(r"^([\w.]+)\s*=\s*(\d+)")


def profile_values(cost_dir, profile):
    values = {}
    with open(os.path.join(cost_dir, profile + ".cost")) as f:
        for line in f:
            if m := LINE_RE.match(line):
                values[m[1]] = int(m[2])
    return values


def host_estimate(args, kernel, overlay, tag):
    name = os.path.splitext(os.path.basename(kernel))[0]
    work = os.path.join(args.work, "fit", tag)
    os.makedirs(work, exist_ok=True)
    so, vcd = os.path.join(work, name + ".so"), os.path.join(work, name + ".vcd")
    acc.run([args.pic18_cc, "--profile", args.profile, "--cost-table", overlay, "-I", acc.HERE,
             "-o", so, kernel], f"{name} (host build)")
    acc.run([args.pic18sim, so, "--cycles", str(BIG_CYCLES), "--vcd", vcd, "--trace", "RB0"],
            f"{name} (pic18sim)")
    return acc.bracket(acc.vcd_edges(vcd), f"{name} (pic18sim)")


def write_overlay(path, keys, probes):
    with open(path, "w") as f:
        for k in keys:
            f.write(f"{k} = {1 + probes.get(k, 0)}\n")


def count_keys(args, keys, kernels, pool):
    """counts[kernel][key] and the constant part of each kernel's estimate."""
    work = os.path.join(args.work, "fit")
    os.makedirs(work, exist_ok=True)
    groups = [keys[i:i + 3] for i in range(0, len(keys), 3)]
    runs = [{}] + [dict(zip(g, (10**6, 10**3, 1))) for g in groups]
    overlays = []
    for i, probes in enumerate(runs):
        path = os.path.join(work, f"probe{i}.cost")
        write_overlay(path, keys, probes)
        overlays.append(path)
    jobs = {(i, k): pool.submit(host_estimate, args, k, overlays[i], f"p{i}")
            for i in range(len(runs)) for k in kernels}
    counts = {k: {} for k in kernels}
    constant = {}
    for k in kernels:
        base = jobs[(0, k)].result()
        for i, group in enumerate(groups, 1):
            extra = jobs[(i, k)].result() - base
            for key, scale in zip(group, (10**6, 10**3, 1)):
                counts[k][key] = extra // scale
                extra %= scale
        constant[k] = base - sum(counts[k].values())
    return counts, constant


def estimates(values, counts, constant, kernels):
    return {k: constant[k] + sum(n * values[key] for key, n in counts[k].items()) for k in kernels}


def mean_error(values, counts, constant, real, kernels):
    est = estimates(values, counts, constant, kernels)
    return sum(abs(est[k] - real[k]) / real[k] for k in kernels) / len(kernels)


def objective(values, counts, constant, real, kernels):
    est = estimates(values, counts, constant, kernels)
    errors = [abs(est[k] - real[k]) / real[k] for k in kernels]
    return (sum(errors) + 2 * sum(max(0.0, e - 0.2) for e in errors)) / len(errors)


def fit(start, floor, free, counts, constant, real, kernels):
    values = dict(start)
    best = objective(values, counts, constant, real, kernels)
    improved = True
    while improved:
        improved = False
        for key in free:
            keep = values[key]
            for v in range(min(floor.get(key, 0), start[key]), 4 * start[key] + 9):
                values[key] = v
                e = objective(values, counts, constant, real, kernels)
                if e < best - 1e-12:
                    best, keep, improved = e, v, True
            values[key] = keep
    return values, best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    acc.tool_arguments(ap)
    ap.add_argument("--cost-dir", required=True)
    ap.add_argument("--keys", help="comma-separated keys to fit (default: all used)")
    ap.add_argument("--holdout", action="store_true")
    ap.add_argument("--reuse", action="store_true")
    args = ap.parse_args()
    start = profile_values(args.cost_dir, args.profile)
    floor = profile_values(args.cost_dir, "xc8-pro")
    keys = sorted(k for k in start if not k.startswith(("lib.", "function.")))
    kernels = args.kernels
    cache = os.path.join(args.work, "fit.json")
    try:
        if args.reuse:
            with open(cache) as f:
                counts, constant, real = json.load(f)
        else:
            os.makedirs(os.path.join(args.work, "real"), exist_ok=True)
            with concurrent.futures.ThreadPoolExecutor(os.cpu_count() or 1) as pool:
                real_jobs = {k: pool.submit(acc.real, args, k, os.path.join(args.work, "real")) for k in kernels}
                counts, constant = count_keys(args, keys, kernels, pool)
                real = {k: f.result() for k, f in real_jobs.items()}
            with open(cache, "w") as f:
                json.dump([counts, constant, real], f)
    except acc.Failure as e:
        print(f"cost-fit: error: {e}", file=sys.stderr)
        return 1
    except (OSError, ValueError) as e:
        print(f"cost-fit: error: {cache}: {e}", file=sys.stderr)
        return 1
    missing = [k for k in kernels if k not in real]
    if missing:
        print(f"cost-fit: error: {cache} has no figures for {missing[0]}: measure again", file=sys.stderr)
        return 1
    for k in kernels:
        for key in keys:
            counts[k].setdefault(key, 0)
    used = [key for key in keys if any(counts[k][key] for k in kernels)]
    free = args.keys.split(",") if args.keys else used
    unknown = [k for k in free if k not in start]
    if unknown:
        print(f"cost-fit: error: not keys of {args.profile}: {', '.join(unknown)}", file=sys.stderr)
        return 2
    before = mean_error(start, counts, constant, real, kernels)
    if args.holdout:
        train, test = kernels[::2], kernels[1::2]
        fitted, _ = fit(start, floor, free, counts, constant, real, train)
        print(f"holdout: fitted on {len(train)} kernels, judged on the other {len(test)}: mean error "
              f"{100 * mean_error(start, counts, constant, real, test):.1f} % before, "
              f"{100 * mean_error(fitted, counts, constant, real, test):.1f} % after "
              f"({100 * mean_error(fitted, counts, constant, real, train):.1f} % on the fitted half)")
    fitted, after = fit(start, floor, free, counts, constant, real, kernels)
    print(f"mean absolute error {100 * before:.1f} % with {args.profile}.cost, {100 * after:.1f} % fitted")
    for key in free:
        mark = "" if fitted[key] == start[key] else f"   # was {start[key]}"
        print(f"{key} = {fitted[key]}{mark}")
    est = estimates(fitted, counts, constant, kernels)
    for k in kernels:
        name = os.path.splitext(os.path.basename(k))[0]
        uses = ", ".join(f"{n} {key}" for key, n in sorted(counts[k].items()) if n)
        print(f"  {name:<16} real {real[k]:>5} fitted {est[k]:>5}  [{uses}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
