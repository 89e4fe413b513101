; SFR loads and stores become __pic18_sfr_read/_write calls, in program order,
; whether or not they are volatile; constant and run-time addresses alike.
; RUN: %opt -passes=pic18 -S %s | %FileCheck %s

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

%union.PIR1bits_t = type { i8 }

@__pic18_sfr = external global [4096 x i8]

; CHECK-LABEL: define void @in_program_order(
; CHECK:      [[A:%.*]] = call i8 @__pic18_sfr_read(i16 3968)
; CHECK:      call void @__pic18_sfr_write(i16 3977, i8 [[A]])
; CHECK:      [[B:%.*]] = call i8 @__pic18_sfr_read(i16 3969)
; CHECK:      call void @__pic18_sfr_write(i16 3978, i8 [[B]])
; CHECK-NOT:  @__pic18_sfr,
; CHECK:      ret void
define void @in_program_order() {
  %a = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3968)
  store volatile i8 %a, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3977)
  %b = load i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3969)
  store i8 %b, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3978)
  ret void
}

; The PIR1bits union of the generated header: a bitcast of the element address.
; CHECK-LABEL: define i8 @through_bits_union(
; CHECK:      [[V:%.*]] = call i8 @__pic18_sfr_read(i16 3998)
; CHECK:      and i8 [[V]], 1
define i8 @through_bits_union() {
  %p = getelementptr inbounds %union.PIR1bits_t, %union.PIR1bits_t* bitcast (i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3998) to %union.PIR1bits_t*), i64 0, i32 0
  %v = load volatile i8, i8* %p
  %bit = and i8 %v, 1
  ret i8 %bit
}

; A variable index: the address is computed from the pointer at run time.
; CHECK-LABEL: define void @indexed(
; CHECK:      [[P:%.*]] = getelementptr inbounds [4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 %i
; CHECK:      [[PI:%.*]] = ptrtoint i8* [[P]] to i64
; CHECK-NEXT: [[OFF:%.*]] = sub i64 [[PI]], ptrtoint ([4096 x i8]* @__pic18_sfr to i64)
; CHECK-NEXT: [[ADDR:%.*]] = trunc i64 [[OFF]] to i16
; CHECK-NEXT: call void @__pic18_sfr_write(i16 [[ADDR]], i8 %v)
define void @indexed(i64 %i, i8 %v) {
  %p = getelementptr inbounds [4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 %i
  store volatile i8 %v, i8* %p
  ret void
}

; Either of two SFRs: still SFR space, with a run-time address.
; CHECK-LABEL: define i8 @selected(
; CHECK:      [[P:%.*]] = select i1 %c
; CHECK:      ptrtoint i8* [[P]] to i64
; CHECK:      call i8 @__pic18_sfr_read(i16
define i8 @selected(i1 %c) {
  %p = select i1 %c, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3968), i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3969)
  %v = load volatile i8, i8* %p
  ret i8 %v
}

; The runtime stub's calling convention: uint8_t (uint16_t), void (uint16_t, uint8_t).
; CHECK: declare hidden zeroext i8 @__pic18_sfr_read(i16 zeroext)
; CHECK: declare hidden void @__pic18_sfr_write(i16 zeroext, i8 zeroext)
