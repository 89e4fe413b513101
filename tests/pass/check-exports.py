#!/usr/bin/env python3
"""Checks that a firmware shared object exports exactly the simulator ABI's
symbols (pic18_abi.h): everything else must stay hidden."""
import subprocess
import sys

ABI = {"__pic18_clock", "__pic18_rt", "__pic18_sfr", "__pic18_pass_info",
       "__pic18_main", "__pic18_isr_high", "__pic18_isr_low"}

out = subprocess.run(["nm", "-D", "--defined-only", sys.argv[1]], check=True,
                     capture_output=True, text=True).stdout
exported = {line.split()[-1] for line in out.splitlines() if line.strip()}
if exported != ABI:
    sys.exit(f"unexpected exports: {sorted(exported - ABI)}, missing: {sorted(ABI - exported)}")
print("exports:", " ".join(sorted(exported)))
