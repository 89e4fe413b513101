; The keys that tell compilers apart (docs/cost-model.md, "How IR maps to the
; table"), with an overlay giving each a distinct value over xc8-pro:
; ptr.generic 100, inplace.write 10, phi.byte 1000, bit.field.toggle 50,
; switch.table 70, switch.table.cases 4, shift.nibble.8 3, shift.byte 40
; (shift.8 2).
; RUN: %split-file %s %t
; RUN: %opt -passes=pic18 -pic18-cost-table=%t/idioms.cost -S %t/fw.ll | %FileCheck %s

;--- idioms.cost
ptr.generic = 100
inplace.write = 10
phi.byte = 1000
bit.field.toggle = 50
switch.table = 70
switch.table.cases = 4
shift.nibble.8 = 3
shift.byte = 40

;--- fw.ll
target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

@buf = global [8 x i8] zeroinitializer
@g = global i8 0
@f = global i8 0

; Through a pointer argument: CLRF 1 + LFSR 2 + ptr.generic 100.
; CHECK-LABEL: define void @through_pointer(
; CHECK:       add i64 %pic18.cycles, 103
define void @through_pointer(i8* %p) {
  store i8 0, i8* %p
  ret void
}

; An array at a variable index is no generic pointer: add.16 2 + 1 + 2.
; CHECK-LABEL: define void @indexed(
; CHECK:       add i64 %pic18.cycles, 5
define void @indexed(i64 %i) {
  %p = getelementptr inbounds [8 x i8], [8 x i8]* @buf, i64 0, i64 %i
  store i8 0, i8* %p
  ret void
}

; g++ on a volatile byte: MOVF 1 + add.8 1 + inplace.write 10.
; CHECK-LABEL: define void @increment(
; CHECK:       add i64 %pic18.cycles, 12
define void @increment() {
  %v = load volatile i8, i8* @g
  %w = add i8 %v, 1
  store volatile i8 %w, i8* @g
  ret void
}

; clang's f.b = !f.b on bit 1 toggles through and/or/xor: bit.field.toggle.
; CHECK-LABEL: define void @field_toggle(
; CHECK:       add i64 %pic18.cycles, 50
define void @field_toggle() {
  %1 = load volatile i8, i8* @f
  %2 = and i8 %1, 2
  %3 = load volatile i8, i8* @f
  %4 = and i8 %3, -3
  %5 = or i8 %4, %2
  %6 = xor i8 %5, 2
  store volatile i8 %6, i8* @f
  ret void
}

; LATC ^= 2: a lone xor with a constant is a BTG, bit.rmw 1.
; CHECK-LABEL: define void @byte_toggle(
; CHECK:       add i64 %pic18.cycles, 1
define void @byte_toggle() {
  %1 = load volatile i8, i8* @f
  %2 = xor i8 %1, 2
  store volatile i8 %2, i8* @f
  ret void
}

; An 8-bit loop counter carried around the loop: phi.byte 1000 + add.8 1 +
; cmp.8 2 + br.cond 2.
; CHECK-LABEL: define void @carried(
; CHECK:       loop:
; CHECK:       add i64 %pic18.cycles, 1005
define void @carried() {
entry:
  br label %loop
loop:
  %i = phi i8 [ 0, %entry ], [ %next, %loop ]
  %next = add nuw i8 %i, 1
  %done = icmp eq i8 %next, 10
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; Four dense cases: 4 x 4 >= 3 x 4 + 3, a jump table.
; CHECK-LABEL: define void @dense(
; CHECK:       add i64 %pic18.cycles, 70
define void @dense(i8 %x) {
entry:
  switch i8 %x, label %done [ i8 0, label %done
                              i8 1, label %done
                              i8 2, label %done
                              i8 3, label %done ]
done:
  ret void
}

; Four sparse cases: a compare chain, switch.base 8 + ceil(2 x 3 / 2).
; CHECK-LABEL: define void @sparse(
; CHECK:       add i64 %pic18.cycles, 11
define void @sparse(i8 %x) {
entry:
  switch i8 %x, label %done [ i8 0, label %done
                              i8 9, label %done
                              i8 50, label %done
                              i8 200, label %done ]
done:
  ret void
}

; Shifts by a constant: 2 positions 2 x 2; 4 by a nibble swap, 3 (not 8);
; 6 as the swap and 2 positions, 3 + 4 (not 12); a whole byte, shift.byte
; per byte of the 32-bit value, 4 x 40; ret.byte 1 or 4 each.
; CHECK-LABEL: define i8 @shift2(
; CHECK:       add i64 %pic18.cycles, 5
define i8 @shift2(i8 %x) {
  %y = shl i8 %x, 2
  ret i8 %y
}
; CHECK-LABEL: define i8 @shift4(
; CHECK:       add i64 %pic18.cycles, 4
define i8 @shift4(i8 %x) {
  %y = lshr i8 %x, 4
  ret i8 %y
}
; CHECK-LABEL: define i8 @shift6(
; CHECK:       add i64 %pic18.cycles, 8
define i8 @shift6(i8 %x) {
  %y = shl i8 %x, 6
  ret i8 %y
}
; CHECK-LABEL: define i32 @shift8(
; CHECK:       add i64 %pic18.cycles, 164
define i32 @shift8(i32 %x) {
  %y = shl i32 %x, 8
  ret i32 %y
}
