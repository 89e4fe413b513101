; The profile (-pic18-profile) selects the cost table and is recorded in
; __pic18_pass_info; a user table (-pic18-cost-table) overrides or extends it.
; "function.NAME = N" makes each call to NAME cost N and its body free.
; RUN: %split-file %s %t
; RUN: %opt -passes=pic18 -S %t/fw.ll | %FileCheck %s --check-prefix=PRO
; RUN: %opt -passes=pic18 -pic18-profile=sdcc -S %t/fw.ll | %FileCheck %s --check-prefix=SDCC
; RUN: %opt -passes=pic18 -pic18-profile=xc8-free -S %t/fw.ll | %FileCheck %s --check-prefix=FREE
; RUN: %opt -passes=pic18 -pic18-cost-table=%t/measured.cost -S %t/fw.ll | %FileCheck %s --check-prefix=MEASURED
; RUN: %not %opt -passes=pic18 -pic18-profile=nope -disable-output %t/fw.ll 2>&1 | %FileCheck %s --check-prefix=NO-PROFILE
; RUN: %not %opt -passes=pic18 -pic18-cost-table=%t/unknown-key.cost -disable-output %t/fw.ll 2>&1 | %FileCheck %s --check-prefix=UNKNOWN-KEY
; RUN: %not %opt -passes=pic18 -pic18-cost-table=%t/bad-value.cost -disable-output %t/fw.ll 2>&1 | %FileCheck %s --check-prefix=BAD-VALUE
; RUN: %not %opt -passes=pic18 -pic18-cost-table=%t/no-equals.cost -disable-output %t/fw.ll 2>&1 | %FileCheck %s --check-prefix=NO-EQUALS
; RUN: %not %opt -passes=pic18 -pic18-cost-table=%t/twice.cost -disable-output %t/fw.ll 2>&1 | %FileCheck %s --check-prefix=TWICE

; PRO:  c"xc8-pro\00"
; SDCC: c"sdcc\00"
; FREE: c"xc8-free\00"
; MEASURED: c"xc8-pro\00"

; call 4 + 2 argument bytes * 2 (XC8) | 7 + 2 * 9 (SDCC) | 500 (measured)
; PRO-LABEL:      define void @caller(
; PRO:            add i64 %pic18.cycles, 8
; SDCC-LABEL:     define void @caller(
; SDCC:           add i64 %pic18.cycles, 25
; FREE-LABEL:     define void @caller(
; FREE:           add i64 %pic18.cycles, 8
; MEASURED-LABEL: define void @caller(
; MEASURED:       add i64 %pic18.cycles, 500

; Global add in place: 1 + 1, + 1 for the MOVLB that xc8-free and sdcc charge,
; + 3 for sdcc's write back through a temporary (inplace.write).
; PRO-LABEL:      define void @slow(
; PRO:            add i64 %pic18.cycles, 2
; SDCC-LABEL:     define void @slow(
; SDCC:           add i64 %pic18.cycles, 6
; FREE-LABEL:     define void @slow(
; FREE:           add i64 %pic18.cycles, 3
; MEASURED-LABEL: define void @slow(
; MEASURED-NOT:   %pic18.cycles
; MEASURED:       ret void

; NO-PROFILE:  error: pic18-pass: cannot read cost table {{.*}}nope.cost: No such file or directory
; UNKNOWN-KEY: error: pic18-pass: {{.*}}unknown-key.cost:2: unknown key 'add.7'
; BAD-VALUE:   error: pic18-pass: {{.*}}bad-value.cost:1: 'fast' is not a cycle count
; NO-EQUALS:   error: pic18-pass: {{.*}}no-equals.cost:1: expected 'key = cycles'
; TWICE:       error: pic18-pass: {{.*}}twice.cost:3: duplicate key 'call'

;--- fw.ll
target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

@counter = global i8 0
define void @caller() {
  call void @slow(i8 1, i8 2)
  ret void
}
define void @slow(i8 %a, i8 %b) {
  %v = load i8, i8* @counter
  %w = add i8 %v, 1
  store i8 %w, i8* @counter
  ret void
}

;--- measured.cost
# measured on the part
function.slow = 500   # CALL to RETURN

;--- unknown-key.cost
add.8 = 1
add.7 = 1

;--- bad-value.cost
call = fast

;--- no-equals.cost
call 4

;--- twice.cost
call = 4
# again
call = 5
