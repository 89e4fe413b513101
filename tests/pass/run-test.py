#!/usr/bin/env python3
"""Runs the RUN: lines of one test file, lit-style, each through bash with
pipefail; fails on the first command that fails.

Substitutions: %s the test file, %S its directory, %t a scratch path for
this test, %opt opt with the pass plugin loaded, %FileCheck, %not,
%split-file, %pic18cc the compile driver."""
import argparse
import pathlib
import re
import shutil
import subprocess
import sys


def run_lines(path):
    lines, pending = [], ""
    for line in path.read_text().splitlines():
        match = re.search(r"RUN:(.*)$", line)
        if not match:
            continue
        command = match.group(1).strip()
        if command.endswith("\\"):
            pending += command[:-1] + " "
        else:
            lines.append(pending + command)
            pending = ""
    return lines


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("test", type=pathlib.Path)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--tools", required=True, help="directory with opt, FileCheck, not, split-file")
    parser.add_argument("--pic18-cc", required=True)
    parser.add_argument("--work", required=True, type=pathlib.Path)
    args = parser.parse_args()

    test = args.test.resolve()
    scratch = args.work / test.stem
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.parent.mkdir(parents=True, exist_ok=True)
    tools = pathlib.Path(args.tools)
    substitutions = {
        "%FileCheck": str(tools / "FileCheck"),
        "%split-file": str(tools / "split-file"),
        "%pic18cc": args.pic18_cc,
        "%opt": f"{tools / 'opt'} -load={args.plugin} -load-pass-plugin={args.plugin}",
        "%not": str(tools / "not"),
        "%S": str(test.parent),
        "%s": str(test),
        "%t": str(scratch),
    }
    pattern = re.compile("|".join(re.escape(key) for key in substitutions))

    commands = run_lines(test)
    if not commands:
        sys.exit(f"{test}: no RUN: lines")
    for command in commands:
        command = pattern.sub(lambda m: substitutions[m.group(0)], command)
        print(f"$ {command}", flush=True)
        result = subprocess.run(["bash", "-o", "pipefail", "-c", command])
        if result.returncode != 0:
            sys.exit(f"{test.name}: command failed with exit status {result.returncode}")


if __name__ == "__main__":
    main()
