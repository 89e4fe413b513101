; Volatile accesses through pointers the pass cannot resolve go to the runtime
; stub, which decides at run time whether they hit SFR space. Accesses to
; known RAM objects, and non-volatile ones, are left alone.
; RUN: %opt -passes=pic18 -S %s | %FileCheck %s

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

@flag = global i8 0
@other = global i8 0
@table = global [4 x i16] zeroinitializer

; CHECK-LABEL: define i8 @load_arg(
; CHECK:      [[R:%.*]] = call i64 @__pic18_dyn_load(i8* %p, i32 1)
; CHECK:      [[V:%.*]] = trunc i64 [[R]] to i8, !pic18.glue
; CHECK:      ret i8 [[V]]
define i8 @load_arg(i8* %p) {
  %v = load volatile i8, i8* %p
  ret i8 %v
}

; CHECK-LABEL: define void @store_arg16(
; CHECK:      [[RAW:%.*]] = bitcast i16* %p to i8*
; CHECK:      [[W:%.*]] = zext i16 %v to i64, !pic18.glue
; CHECK-NEXT: call void @__pic18_dyn_store(i8* [[RAW]], i64 [[W]], i32 2)
define void @store_arg16(i16* %p, i16 %v) {
  store volatile i16 %v, i16* %p
  ret void
}

; A pointer loaded from memory; float and pointer values travel as raw bits.
; CHECK-LABEL: define float @load_float(
; CHECK:      [[R:%.*]] = call i64 @__pic18_dyn_load(i8* {{%.*}}, i32 4)
; CHECK:      [[T:%.*]] = trunc i64 [[R]] to i32
; CHECK:      bitcast i32 [[T]] to float
define float @load_float(float** %pp) {
  %p = load float*, float** %pp
  %v = load volatile float, float* %p
  ret float %v
}

; CHECK-LABEL: define void @store_pointer(
; CHECK:      ptrtoint i8* %v to i64
; CHECK:      call void @__pic18_dyn_store(i8* {{%.*}}, i64 {{%.*}}, i32 8)
define void @store_pointer(i8** %p, i8* %v) {
  store volatile i8* %v, i8** %p
  ret void
}

; CHECK-LABEL: define i8 @from_int(
; CHECK:      call i64 @__pic18_dyn_load(
define i8 @from_int(i64 %address) {
  %p = inttoptr i64 %address to i8*
  %v = load volatile i8, i8* %p
  ret i8 %v
}

; CHECK-LABEL: define i8 @phi_of_unknown(
; CHECK:      call i64 @__pic18_dyn_load(
define i8 @phi_of_unknown(i1 %c, i8* %p) {
entry:
  br i1 %c, label %a, label %b
a:
  br label %b
b:
  %q = phi i8* [ %p, %entry ], [ @flag, %a ]
  %v = load volatile i8, i8* %q
  ret i8 %v
}

; Known RAM: globals (also through select or a variable index) and locals.
; CHECK-LABEL: define i16 @known_ram(
; CHECK-NOT:  __pic18_dyn
; CHECK:      ret i16
define i16 @known_ram(i1 %c, i64 %i) {
  %local = alloca i8
  store volatile i8 1, i8* %local
  %p = select i1 %c, i8* @flag, i8* @other
  %v = load volatile i8, i8* %p
  %e = getelementptr inbounds [4 x i16], [4 x i16]* @table, i64 0, i64 %i
  %w = load volatile i16, i16* %e
  ret i16 %w
}

; Non-volatile access through an unknown pointer is ordinary C.
; CHECK-LABEL: define i8 @non_volatile(
; CHECK-NOT:  __pic18_dyn
; CHECK:      load i8, i8* %p
define i8 @non_volatile(i8* %p) {
  %v = load i8, i8* %p
  ret i8 %v
}

; CHECK: declare hidden i64 @__pic18_dyn_load(i8*, i32)
; CHECK: declare hidden void @__pic18_dyn_store(i8*, i64, i32)
