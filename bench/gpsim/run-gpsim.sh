#!/usr/bin/env bash
# Times gpsim on the Timer0 benchmark workloads, the reference pic18sim is compared with.
#
#   bench/gpsim/run-gpsim.sh [CYCLES [WORKLOAD...]]    CYCLES default 1e8; WORKLOAD idle, busy
#
# prints per workload:
#   gpsim workload=idle cycles=100000000 wall_s=1.72 cycles_per_s=5.8e+07 isr_count=390624
#
# gpsim runs without its GUI (-i, so no display is needed) and without loading sources
# (-S disable), from a command file that sets a cycle breakpoint, runs to it and prints the
# ISR's counter. -p is not given: the .cod file names the processor. stdin is /dev/null so
# that gpsim can never wait for a command. The wall time includes gpsim's start-up (about
# 20 ms). The run fails unless gpsim reports the cycle break and the ISR count is
# cycles/256 within 2 (the ISR first runs at cycle 268, then every 256 cycles).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
cycles=$(printf '%.0f' "${1:-1e8}")
shift || true
workloads=("$@")
[ ${#workloads[@]} -gt 0 ] || workloads=(idle busy)

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source_of() {
    case "$1" in
    idle) echo "$here/t0toggle.asm" ;;
    busy) echo "$here/t0toggle_busy.asm" ;;
    *) echo "unknown workload: $1 (idle or busy)" >&2; exit 2 ;;
    esac
}

# Prints the 32-bit little-endian counter count0..count3 from gpsim's "countN = 0x.." lines
# (the first one follows a prompt; gpsim writes NUL bytes too, hence grep -a and tr).
isr_count() {
    local total=0 i byte
    for i in 3 2 1 0; do
        byte=$(tr -d '\000' <"$1" | sed -n "s/.*count$i = 0x\([0-9a-fA-F]*\)\$/\1/p")
        total=$((total * 256 + 16#${byte:?count$i missing from gpsim output}))
    done
    echo "$total"
}

run_workload() {
    local name=$1 cod="$tmp/$1.cod" log="$tmp/$1.log"
    gpasm -p18f258 -I "$here" -o "$tmp/$name.hex" "$(source_of "$name")" >"$tmp/$name.gpasm"
    printf 'break c %s\nrun\ncount0\ncount1\ncount2\ncount3\nquit\n' "$cycles" >"$tmp/$name.stc"

    # A script line gpsim rejects can leave it running for ever: cap it at 1e6 cycles/s.
    local start end status=0
    start=$(date +%s%N)
    timeout $((60 + cycles / 1000000)) \
        gpsim -i -S disable -s "$cod" -c "$tmp/$name.stc" </dev/null >"$log" 2>&1 || status=$?
    end=$(date +%s%N)

    if [ $status -ne 0 ] || ! grep -aq "cycle break: .* = $cycles\$" "$log"; then
        echo "gpsim (exit $status) did not reach cycle $cycles; its output:" >&2
        tr -d '\000' <"$log" >&2
        exit 1
    fi
    local count
    count=$(isr_count "$log")
    if [ $((count - cycles / 256)) -gt 2 ] || [ $((cycles / 256 - count)) -gt 2 ]; then
        echo "ISR count $count is not cycles/256 = $((cycles / 256))" >&2
        exit 1
    fi
    awk -v w="$name" -v c="$cycles" -v ns=$((end - start)) -v n="$count" 'BEGIN {
        s = ns / 1e9
        printf "gpsim workload=%s cycles=%.0f wall_s=%.2f cycles_per_s=%.3g isr_count=%d\n", w, c, s, c / s, n
    }'
}

for w in "${workloads[@]}"; do
    source_of "$w" >/dev/null
done
for w in "${workloads[@]}"; do
    run_workload "$w"
done
