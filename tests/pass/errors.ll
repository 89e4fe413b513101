; Misuses of SFR space and of interrupt functions are compile errors that
; name the function (and, with debug info, the source line: driver.test).
; RUN: %split-file %s %t
; RUN: %not %opt -passes=pic18 -disable-output %t/wide.ll 2>&1 | %FileCheck %s --check-prefix=WIDE
; RUN: %not %opt -passes=pic18 -disable-output %t/float.ll 2>&1 | %FileCheck %s --check-prefix=FLOAT
; RUN: %not %opt -passes=pic18 -disable-output %t/below.ll 2>&1 | %FileCheck %s --check-prefix=BELOW
; RUN: %not %opt -passes=pic18 -disable-output %t/past.ll 2>&1 | %FileCheck %s --check-prefix=PAST
; RUN: %not %opt -passes=pic18 -disable-output %t/atomic.ll 2>&1 | %FileCheck %s --check-prefix=ATOMIC
; RUN: %not %opt -passes=pic18 -disable-output %t/memset.ll 2>&1 | %FileCheck %s --check-prefix=MEMSET
; RUN: %not %opt -passes=pic18 -disable-output %t/vector.ll 2>&1 | %FileCheck %s --check-prefix=VECTOR
; RUN: %not %opt -passes=pic18 -disable-output %t/two-high.ll 2>&1 | %FileCheck %s --check-prefix=TWO-HIGH
; RUN: %not %opt -passes=pic18 -disable-output %t/isr-args.ll 2>&1 | %FileCheck %s --check-prefix=ISR-ARGS
; RUN: %not %opt -passes=pic18 -disable-output %t/priority.ll 2>&1 | %FileCheck %s --check-prefix=PRIORITY
; RUN: %not %opt -passes=pic18 -disable-output %t/main-args.ll 2>&1 | %FileCheck %s --check-prefix=MAIN-ARGS
; RUN: %not %opt -passes=pic18 -disable-output %t/reserved.ll 2>&1 | %FileCheck %s --check-prefix=RESERVED
; RUN: %not %opt -passes=pic18 -disable-output %t/host-exit.ll 2>&1 | %FileCheck %s --check-prefix=HOST-EXIT
; RUN: %not %opt -passes=pic18 -disable-output %t/host-puts.ll 2>&1 | %FileCheck %s --check-prefix=HOST-PUTS
; RUN: %opt -passes=pic18 -disable-output %t/math-call.ll

; WIDE: error: {{.*}}pic18-pass: 64-bit access to SFR 0xFD6 in function foo: the PIC18 has 8-bit registers
; FLOAT: error: {{.*}}pic18-pass: access of type 'float' to SFR 0xF81 in function foo: SFRs are 8-bit integer registers
; BELOW: error: {{.*}}pic18-pass: access to 0x100 through __pic18_sfr in function foo: that is below SFR space (0xF00)
; PAST: error: {{.*}}pic18-pass: 16-bit access to SFR 0xFFF in function foo: it runs past the end of SFR space (0xFFF)
; ATOMIC: error: {{.*}}pic18-pass: atomic access to SFR 0xF8A in function foo: SFR accesses are plain byte reads and writes
; MEMSET: error: {{.*}}pic18-pass: block copy or fill (memcpy/memset) of SFR 0xF80 in function foo: copy SFRs one register at a time
; VECTOR: error: {{.*}}pic18-pass: volatile access of type '<4 x i8>' through a pointer in function foo: only 1, 2, 4 and 8-byte
; TWO-HIGH: error: {{.*}}pic18-pass: a second high-priority interrupt in function b: the PIC18 has one vector per priority; a is already one
; ISR-ARGS: error: {{.*}}pic18-pass: interrupt function with parameters or a return value in function isr: an ISR must be 'void f(void)'
; PRIORITY: error: {{.*}}pic18-pass: unknown interrupt priority 'medium' in function isr: use high_priority or low_priority
; MAIN-ARGS: error: {{.*}}pic18-pass: main with parameters in function main: firmware main is 'void main(void)'
; RESERVED: error: {{.*}}pic18-pass: function name __pic18_isr_high in function __pic18_isr_high: it is reserved for the simulator's entry point
; HOST-EXIT: error: {{.*}}pic18-pass: call to exit() in function foo: the PIC18 has no process to end and no console: firmware cannot call it
; HOST-PUTS: error: {{.*}}pic18-pass: call to puts() in function foo

;--- wide.ll
@__pic18_sfr = external global [4096 x i8]
define i64 @foo() {
  %v = load volatile i64, i64* bitcast (i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4054) to i64*)
  ret i64 %v
}

;--- float.ll
@__pic18_sfr = external global [4096 x i8]
define float @foo() {
  %v = load volatile float, float* bitcast (i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3969) to float*)
  ret float %v
}

;--- below.ll
@__pic18_sfr = external global [4096 x i8]
define void @foo() {
  store volatile i8 1, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 256)
  ret void
}

;--- past.ll
@__pic18_sfr = external global [4096 x i8]
define i16 @foo() {
  %v = load volatile i16, i16* bitcast (i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4095) to i16*)
  ret i16 %v
}

;--- atomic.ll
@__pic18_sfr = external global [4096 x i8]
define void @foo() {
  %old = atomicrmw or i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3978), i8 1 seq_cst
  ret void
}

;--- memset.ll
@__pic18_sfr = external global [4096 x i8]
declare void @llvm.memset.p0i8.i64(i8*, i8, i64, i1)
define void @foo() {
  call void @llvm.memset.p0i8.i64(i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3968), i8 0, i64 5, i1 true)
  ret void
}

;--- vector.ll
define <4 x i8> @foo(<4 x i8>* %p) {
  %v = load volatile <4 x i8>, <4 x i8>* %p
  ret <4 x i8> %v
}

;--- two-high.ll
@hp = private unnamed_addr constant [30 x i8] c"pic18.interrupt.high_priority\00", section "llvm.metadata"
@plain = private unnamed_addr constant [17 x i8] c"pic18.interrupt.\00", section "llvm.metadata"
@llvm.global.annotations = appending global [2 x { i8*, i8*, i8*, i32, i8* }] [
  { i8*, i8*, i8*, i32, i8* } { i8* bitcast (void ()* @a to i8*), i8* getelementptr inbounds ([30 x i8], [30 x i8]* @hp, i32 0, i32 0), i8* null, i32 1, i8* null },
  { i8*, i8*, i8*, i32, i8* } { i8* bitcast (void ()* @b to i8*), i8* getelementptr inbounds ([17 x i8], [17 x i8]* @plain, i32 0, i32 0), i8* null, i32 2, i8* null }
], section "llvm.metadata"
define void @a() {
  ret void
}
define void @b() {
  ret void
}

;--- isr-args.ll
@hp = private unnamed_addr constant [30 x i8] c"pic18.interrupt.high_priority\00", section "llvm.metadata"
@llvm.global.annotations = appending global [1 x { i8*, i8*, i8*, i32, i8* }] [
  { i8*, i8*, i8*, i32, i8* } { i8* bitcast (i8 (i8)* @isr to i8*), i8* getelementptr inbounds ([30 x i8], [30 x i8]* @hp, i32 0, i32 0), i8* null, i32 1, i8* null }
], section "llvm.metadata"
define i8 @isr(i8 %x) {
  ret i8 %x
}

;--- priority.ll
@medium = private unnamed_addr constant [23 x i8] c"pic18.interrupt.medium\00", section "llvm.metadata"
@llvm.global.annotations = appending global [1 x { i8*, i8*, i8*, i32, i8* }] [
  { i8*, i8*, i8*, i32, i8* } { i8* bitcast (void ()* @isr to i8*), i8* getelementptr inbounds ([23 x i8], [23 x i8]* @medium, i32 0, i32 0), i8* null, i32 1, i8* null }
], section "llvm.metadata"
define void @isr() {
  ret void
}

;--- main-args.ll
define i32 @main(i32 %argc, i8** %argv) {
  ret i32 0
}

;--- reserved.ll
@hp = private unnamed_addr constant [30 x i8] c"pic18.interrupt.high_priority\00", section "llvm.metadata"
@llvm.global.annotations = appending global [1 x { i8*, i8*, i8*, i32, i8* }] [
  { i8*, i8*, i8*, i32, i8* } { i8* bitcast (void ()* @isr to i8*), i8* getelementptr inbounds ([30 x i8], [30 x i8]* @hp, i32 0, i32 0), i8* null, i32 1, i8* null }
], section "llvm.metadata"
define void @isr() {
  ret void
}
define void @__pic18_isr_high() {
  ret void
}

;--- host-exit.ll
target triple = "x86_64-pc-linux-gnu"
declare void @exit(i32)
define void @foo() {
  call void @exit(i32 1)
  ret void
}

;--- host-puts.ll
target triple = "x86_64-pc-linux-gnu"
@msg = constant [3 x i8] c"hi\00"
declare i32 @puts(i8*)
define void @foo() {
  %r = call i32 @puts(i8* getelementptr ([3 x i8], [3 x i8]* @msg, i64 0, i64 0))
  ret void
}

;--- math-call.ll
target triple = "x86_64-pc-linux-gnu"
declare float @sinf(float)
define float @foo(float %x) {
  %s = call float @sinf(float %x)
  ret float %s
}
