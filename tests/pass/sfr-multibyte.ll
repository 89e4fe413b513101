; Multi-byte SFR accesses are split as XC8 does, which Timer0/Timer1 16-bit
; buffering relies on: reads low byte first, writes high byte first.
; RUN: %opt -passes=pic18 -S %s | %FileCheck %s

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

@__pic18_sfr = external global [4096 x i8]

; TMR1 = TMR1L (0xFCE) | TMR1H (0xFCF) << 8
; CHECK-LABEL: define i16 @read_tmr1(
; CHECK:      [[L:%.*]] = call i8 @__pic18_sfr_read(i16 4046)
; CHECK:      [[LW:%.*]] = zext i8 [[L]] to i16, !pic18.glue
; CHECK:      [[H:%.*]] = call i8 @__pic18_sfr_read(i16 4047)
; CHECK:      [[HW:%.*]] = zext i8 [[H]] to i16, !pic18.glue
; CHECK-NEXT: [[HS:%.*]] = shl i16 [[HW]], 8, !pic18.glue
; CHECK-NEXT: [[V:%.*]] = or i16 [[LW]], [[HS]], !pic18.glue
; CHECK:      ret i16 [[V]]
define i16 @read_tmr1() {
  %v = load volatile i16, i16* bitcast (i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4046) to i16*)
  ret i16 %v
}

; CHECK-LABEL: define void @write_tmr1_constant(
; CHECK:      call void @__pic18_sfr_write(i16 4047, i8 18)
; CHECK:      call void @__pic18_sfr_write(i16 4046, i8 52)
define void @write_tmr1_constant() {
  store volatile i16 4660, i16* bitcast (i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4046) to i16*)
  ret void
}

; CHECK-LABEL: define void @write_tmr1(
; CHECK:      [[HI:%.*]] = lshr i16 %v, 8, !pic18.glue
; CHECK-NEXT: [[H:%.*]] = trunc i16 [[HI]] to i8, !pic18.glue
; CHECK-NEXT: call void @__pic18_sfr_write(i16 4047, i8 [[H]])
; CHECK:      [[L:%.*]] = trunc i16 %v to i8, !pic18.glue
; CHECK-NEXT: call void @__pic18_sfr_write(i16 4046, i8 [[L]])
define void @write_tmr1(i16 %v) {
  store volatile i16 %v, i16* bitcast (i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4046) to i16*)
  ret void
}

; CHECK-LABEL: define i32 @read32(
; CHECK:      call i8 @__pic18_sfr_read(i16 4000)
; CHECK:      call i8 @__pic18_sfr_read(i16 4001)
; CHECK:      call i8 @__pic18_sfr_read(i16 4002)
; CHECK:      call i8 @__pic18_sfr_read(i16 4003)
define i32 @read32() {
  %v = load volatile i32, i32* bitcast (i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4000) to i32*)
  ret i32 %v
}

; CHECK-LABEL: define void @write24(
; CHECK:      call void @__pic18_sfr_write(i16 4002, i8 1)
; CHECK:      call void @__pic18_sfr_write(i16 4001, i8 2)
; CHECK:      call void @__pic18_sfr_write(i16 4000, i8 3)
define void @write24() {
  store volatile i24 66051, i24* bitcast (i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4000) to i24*)
  ret void
}

; A run-time address: each byte's address is base + n.
; CHECK-LABEL: define i16 @read_indexed(
; CHECK:      [[A:%.*]] = trunc i64 {{%.*}} to i16, !pic18.glue
; CHECK:      call i8 @__pic18_sfr_read(i16 [[A]])
; CHECK:      [[A1:%.*]] = add i16 [[A]], 1, !pic18.glue
; CHECK:      call i8 @__pic18_sfr_read(i16 [[A1]])
define i16 @read_indexed(i64 %i) {
  %p = getelementptr inbounds [4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 %i
  %w = bitcast i8* %p to i16*
  %v = load volatile i16, i16* %w
  ret i16 %v
}
