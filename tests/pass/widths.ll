; Operations are charged at the width a PIC18 compiler computes them at
; (Widths.cpp, docs/cost-model.md "Widths"), xc8-pro figures:
; add.8 1, add.16 2, add.32 4, cmp.8/16 2, cmp.32 4, shift.16 3, shift.32 5,
; mul.16 13, mul.32 58, ext.zero 1, ext.sign 2, br.cond 2, ret.byte 1.
; RUN: %opt -passes=pic18 -S %s | %FileCheck %s

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

@table = global [4 x i16] zeroinitializer

; A loop counter IndVarSimplify widened to 64 bits, 0..16: SCEV's range makes
; it 8-bit: add.8 1 + cmp.8 2 + br.cond 2 (64-bit: 8 + 8 + 2).
; CHECK-LABEL: define void @widened_counter(
; CHECK:       loop:
; CHECK:       add i64 %pic18.cycles, 5
define void @widened_counter() {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %next, %loop ]
  %next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %next, 16
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; A 16-bit counter is the C type: no range narrowing below it, add.16 2 +
; cmp.16 2 + br.cond 2.
; CHECK-LABEL: define void @counter16(
; CHECK:       loop:
; CHECK:       add i64 %pic18.cycles, 6
define void @counter16() {
entry:
  br label %loop
loop:
  %i = phi i16 [ 0, %entry ], [ %next, %loop ]
  %next = add nuw nsw i16 %i, 1
  %done = icmp eq i16 %next, 20
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; (a + b) >> 1 of two bytes promoted to int, kept as a byte: the add's 9
; bits make it 16-bit (2) and so the shift (3); each zext materialises one
; byte (1 + 1); the result byte ret.byte 1 (32-bit: 6 + 4 + 5 + 1).
; CHECK-LABEL: define i8 @promoted(
; CHECK:       add i64 %pic18.cycles, 8
define i8 @promoted(i8 %a, i8 %b) {
  %x = zext i8 %a to i32
  %y = zext i8 %b to i32
  %s = add nuw nsw i32 %x, %y
  %h = lshr i32 %s, 1
  %r = trunc i32 %h to i8
  ret i8 %r
}

; A byte times 10 needs 12 bits: mul.16 13, its zext 1 byte, the 32-bit
; result returned as 4 bytes (mul.32 would be 58).
; CHECK-LABEL: define i32 @byte_times_ten(
; CHECK:       add i64 %pic18.cycles, 18
define i32 @byte_times_ten(i8 %a) {
  %x = zext i8 %a to i32
  %m = mul nuw nsw i32 %x, 10
  ret i32 %m
}

; An index sign-extended to 64 bits for the address: the address is 16-bit,
; so the extension adds nothing (4 bytes: 8); GEP add.16 2 + shift.16 3,
; load 2 + LFSR 2, ret 2.
; CHECK-LABEL: define i16 @index(
; CHECK:       add i64 %pic18.cycles, 11
define i16 @index(i32 %i) {
  %x = sext i32 %i to i64
  %p = getelementptr inbounds [4 x i16], [4 x i16]* @table, i64 0, i64 %x
  %v = load i16, i16* %p
  ret i16 %v
}

; x += 256 leaves the low byte alone: 3 bytes of add.8, 3 (add.32 4); the
; arguments and result stay 4 bytes: ret 4.
; CHECK-LABEL: define i32 @plus256(
; CHECK:       add i64 %pic18.cycles, 7
define i32 @plus256(i32 %x) {
  %y = add i32 %x, 256
  ret i32 %y
}

; A 32-bit compare whose operands are bytes is an 8-bit compare: cmp.8 2 +
; ret 1 + the zexts the compare computes with (none: 8-bit).
; CHECK-LABEL: define i1 @narrow_compare(
; CHECK:       add i64 %pic18.cycles, 3
define i1 @narrow_compare(i8 %a, i8 %b) {
  %x = zext i8 %a to i32
  %y = zext i8 %b to i32
  %c = icmp ult i32 %x, %y
  ret i1 %c
}

; A compare is charged at its operands' width, not its i1 result's: a 16-bit
; count tested against 0 is cmp.zero.16 1, a 32-bit compare of full-width
; values cmp.32 4 (+ ret.byte 1 each).
; CHECK-LABEL: define i1 @is_zero16(
; CHECK:       add i64 %pic18.cycles, 2
define i1 @is_zero16(i16 %x) {
  %c = icmp eq i16 %x, 0
  ret i1 %c
}
; CHECK-LABEL: define i1 @less32(
; CHECK:       add i64 %pic18.cycles, 5
define i1 @less32(i32 %a, i32 %b) {
  %c = icmp ult i32 %a, %b
  ret i1 %c
}
