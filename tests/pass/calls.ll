; Call costs: firmware calls (CALL/RETURN + argument bytes) end a segment;
; math library routines cost their table entry and do not; memory
; intrinsics cost per byte, at run time when the length is not a constant.
; RUN: %opt -passes=pic18 -S %s | %FileCheck %s

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

@buffer = global [16 x i8] zeroinitializer
@copy = global [16 x i8] zeroinitializer

declare void @two_args(i8, i16)
declare float @sinf(float)
declare double @sin(double)
declare float @llvm.sqrt.f32(float)
declare double @llvm.fabs.f64(double)
declare i8 @llvm.umax.i8(i8, i8)
declare void @llvm.memcpy.p0i8.p0i8.i64(i8*, i8*, i64, i1)
declare void @llvm.memset.p0i8.i64(i8*, i8, i64, i1)

; 4 + 3 argument bytes * 2 = 10, then the return (0) in a segment of its own
; that costs nothing.
; CHECK-LABEL: define void @firmware_call(
; CHECK:       add i64 %pic18.cycles, 10
; CHECK:       call void @two_args(i8 1, i16 2)
; CHECK-NOT:   %pic18.cycles
; CHECK:       ret void
define void @firmware_call() {
  call void @two_args(i8 1, i16 2)
  ret void
}

; Through a pointer: + call.indirect 8.
; CHECK-LABEL: define void @indirect_call(
; CHECK:       add i64 %pic18.cycles, 12
define void @indirect_call(void ()* %f) {
  call void %f()
  ret void
}

; sinf 5561, sin falls back to sinf's entry, sqrtf 6553, fabs 17, and the
; 4-byte return 4: one segment.
; CHECK-LABEL: define float @math(
; CHECK:       add i64 %pic18.cycles, 17696
; CHECK-NOT:   %pic18.cycles
; CHECK:       ret float
define float @math(float %x, double %y) {
  %a = call float @sinf(float %x)
  %b = call double @sin(double %y)
  %c = call float @llvm.sqrt.f32(float %a)
  %d = call double @llvm.fabs.f64(double %b)
  ret float %c
}

; memcpy of 10 bytes: 2 LFSR (4) + 10 * 5; umax: compare 2 + branch 2 +
; MOVFF 2; return 1.
; CHECK-LABEL: define i8 @intrinsics(
; CHECK:       add i64 %pic18.cycles, 61
define i8 @intrinsics(i8 %a, i8 %b) {
  call void @llvm.memcpy.p0i8.p0i8.i64(i8* getelementptr inbounds ([16 x i8], [16 x i8]* @copy, i64 0, i64 0), i8* getelementptr inbounds ([16 x i8], [16 x i8]* @buffer, i64 0, i64 0), i64 10, i1 false)
  %m = call i8 @llvm.umax.i8(i8 %a, i8 %b)
  ret i8 %m
}

; memset of n bytes: LFSR 2 + 4 per byte, charged at run time.
; CHECK-LABEL: define void @fill(
; CHECK:       [[PER_BYTE:%.*]] = mul i64 %n, 4
; CHECK-NEXT:  [[COST:%.*]] = add i64 2, [[PER_BYTE]]
; CHECK-NEXT:  %pic18.cycles = load i64
; CHECK-NEXT:  add i64 %pic18.cycles, [[COST]]
; CHECK:       call void @llvm.memset
define void @fill(i64 %n) {
  call void @llvm.memset.p0i8.i64(i8* getelementptr inbounds ([16 x i8], [16 x i8]* @buffer, i64 0, i64 0), i8 0, i64 %n, i1 false)
  ret void
}
