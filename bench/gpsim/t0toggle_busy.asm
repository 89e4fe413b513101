; Benchmark workload "busy": as t0toggle.asm, but the main loop increments a 32-bit counter
; (work0..work3) and mixes it into `mix` with ALU ops, 12 Tcy per iteration.
; Assemble: gpasm -p18f258 -I <this directory> t0toggle_busy.asm
#define BUSY
        include "t0toggle.asm"
