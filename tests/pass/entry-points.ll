; main and the __interrupt() functions are exported under the loader's fixed
; names, interrupts charge their prologue at entry and epilogue before each
; return, and __pic18_pass_info describes the file. LLVM 14 runs the
; end-of-pipeline hook at -O0 too: the default<O0> run checks that.
; RUN: %split-file %s %t
; RUN: %opt -passes=pic18 -S %t/isr.ll | %FileCheck %s --check-prefix=ISR
; RUN: %opt -passes='default<O0>' -S %t/isr.ll | %FileCheck %s --check-prefix=ISR
; RUN: %opt -passes=pic18 -S %t/plain.ll | %FileCheck %s --check-prefix=PLAIN

;--- isr.ll
target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

@flag = hidden global i8 0
@high = private unnamed_addr constant [30 x i8] c"pic18.interrupt.high_priority\00", section "llvm.metadata"
@low = private unnamed_addr constant [29 x i8] c"pic18.interrupt.low_priority\00", section "llvm.metadata"
@other = private unnamed_addr constant [6 x i8] c"other\00", section "llvm.metadata"
@file = private unnamed_addr constant [5 x i8] c"fw.c\00", section "llvm.metadata"
@llvm.global.annotations = appending global [3 x { i8*, i8*, i8*, i32, i8* }] [
  { i8*, i8*, i8*, i32, i8* } { i8* bitcast (void ()* @isr to i8*), i8* getelementptr inbounds ([30 x i8], [30 x i8]* @high, i32 0, i32 0), i8* getelementptr inbounds ([5 x i8], [5 x i8]* @file, i32 0, i32 0), i32 3, i8* null },
  { i8*, i8*, i8*, i32, i8* } { i8* bitcast (void ()* @isr_low to i8*), i8* getelementptr inbounds ([29 x i8], [29 x i8]* @low, i32 0, i32 0), i8* getelementptr inbounds ([5 x i8], [5 x i8]* @file, i32 0, i32 0), i32 4, i8* null },
  { i8*, i8*, i8*, i32, i8* } { i8* bitcast (void ()* @helper to i8*), i8* getelementptr inbounds ([6 x i8], [6 x i8]* @other, i32 0, i32 0), i8* getelementptr inbounds ([5 x i8], [5 x i8]* @file, i32 0, i32 0), i32 5, i8* null }
], section "llvm.metadata"
@llvm.compiler.used = appending global [2 x i8*] [i8* bitcast (void ()* @isr to i8*), i8* bitcast (void ()* @isr_low to i8*)], section "llvm.metadata"

; ISR: @__pic18_profile = private unnamed_addr constant [8 x i8] c"xc8-pro\00"
; ISR: @__pic18_pass_info = constant { i32, i32, i8*, i32, i32 } { i32 1345402963, i32 4, i8* getelementptr inbounds ([8 x i8], [8 x i8]* @__pic18_profile, i32 0, i32 0), i32 1, i32 1 }

; Prologue 5 + flag = 1 (MOVLW + MOVWF) 2 + epilogue 6.
; ISR-LABEL: define void @__pic18_isr_high()
; ISR:       add i64 %pic18.cycles, 13
; ISR-NOT:   %pic18.cycles
; ISR:       ret void
define hidden void @isr() {
  store volatile i8 1, i8* @flag
  ret void
}

; A static ISR is exported too. Entry: prologue 10 + load 1 + test 0 + branch 2;
; each return: epilogue 11 (+ 2 for the store).
; ISR-LABEL: define void @__pic18_isr_low()
; ISR:       add i64 %pic18.cycles, 13
; ISR:       zero:
; ISR-NEXT:  %pic18.cycles{{[0-9]+}} = load i64
; ISR-NEXT:  add i64 %pic18.cycles{{[0-9]+}}, 11
; ISR:       set:
; ISR-NEXT:  %pic18.cycles{{[0-9]+}} = load i64
; ISR-NEXT:  add i64 %pic18.cycles{{[0-9]+}}, 13
define internal void @isr_low() {
entry:
  %v = load volatile i8, i8* @flag
  %c = icmp eq i8 %v, 0
  br i1 %c, label %zero, label %set
zero:
  ret void
set:
  store volatile i8 2, i8* @flag
  ret void
}

; Other annotations are not interrupts.
; ISR-LABEL: define hidden void @helper()
define hidden void @helper() {
  ret void
}

; ISR-LABEL: define void @__pic18_main()
define hidden void @main() {
  ret void
}

;--- plain.ll
target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

; A file without interrupts carries a weak marker, so that the file that
; defines them decides the flags at link time.
; PLAIN: @__pic18_pass_info = weak constant { i32, i32, i8*, i32, i32 } { i32 1345402963, i32 4, i8* getelementptr inbounds ([8 x i8], [8 x i8]* @__pic18_profile, i32 0, i32 0), i32 0, i32 0 }
; PLAIN-LABEL: define i32 @__pic18_main()
define i32 @main() {
  ret i32 0
}
