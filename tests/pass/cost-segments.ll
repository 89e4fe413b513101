; Each block is cut into cost segments that end right after an SFR access or a
; firmware call, and at the block end. A segment's cost is charged, and the
; horizon checked, at its start, so the check precedes the segment's SFR
; access. The sync call sits in an unlikely side block.
; RUN: %opt -passes=pic18 -S %s | %FileCheck %s

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

@__pic18_sfr = external global [4096 x i8]
@g = global i8 0

declare void @helper(i8)

; The clock is referenced directly (dso_local), yet stays exported.
; CHECK: @__pic18_clock = external protected global { i64, i64 }

; load 1 + add 1 + in-place store 0 + PORTB read 1 = 3 | call 4 + 1 argument
; byte 2 = 6 | CLRF 1 + return 0 = 1
; CHECK-LABEL: define void @segments()
; CHECK-NEXT:  %pic18.cycles = load i64, i64* getelementptr inbounds ({ i64, i64 }, { i64, i64 }* @__pic18_clock, i32 0, i32 0)
; CHECK-NEXT:  [[NOW:%.*]] = add i64 %pic18.cycles, 3
; CHECK-NEXT:  store i64 [[NOW]], i64* getelementptr inbounds ({ i64, i64 }, { i64, i64 }* @__pic18_clock, i32 0, i32 0)
; CHECK-NEXT:  %pic18.horizon = load i64, i64* getelementptr inbounds ({ i64, i64 }, { i64, i64 }* @__pic18_clock, i32 0, i32 1)
; CHECK-NEXT:  %pic18.due = icmp uge i64 [[NOW]], %pic18.horizon
; CHECK-NEXT:  br i1 %pic18.due, label %pic18.sync, label %[[BODY:.*]], !prof [[UNLIKELY:![0-9]+]]
; CHECK:       pic18.sync:
; CHECK-NEXT:  call void @__pic18_sync()
; CHECK-NEXT:  br label %[[BODY]]
; CHECK:       [[BODY]]:
; CHECK-NEXT:  %a = load i8, i8* @g
; CHECK-NEXT:  %b = add i8 %a, 5
; CHECK-NEXT:  store i8 %b, i8* @g
; CHECK-NEXT:  [[P:%.*]] = call i8 @__pic18_sfr_read(i16 3969)
; CHECK-NEXT:  %pic18.cycles1 = load i64
; CHECK-NEXT:  add i64 %pic18.cycles1, 6
; CHECK:       call void @__pic18_sync()
; CHECK:       call void @helper(i8 [[P]])
; CHECK-NEXT:  %pic18.cycles{{[0-9]+}} = load i64
; CHECK-NEXT:  add i64 %pic18.cycles{{[0-9]+}}, 1
; CHECK:       call void @__pic18_sync()
; CHECK:       store i8 0, i8* @g
; CHECK-NEXT:  ret void
define void @segments() {
  %a = load i8, i8* @g
  %b = add i8 %a, 5
  store i8 %b, i8* @g
  %p = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3969)
  call void @helper(i8 %p)
  store i8 0, i8* @g
  ret void
}

; Segments costing nothing get no check: here the branch falls through to
; the next block and the return is free.
; CHECK-LABEL: define void @zero_cost_segments()
; CHECK:       add i64 %pic18.cycles, 1
; CHECK:       call i8 @__pic18_sfr_read(i16 3969)
; CHECK-NOT:   %pic18.cycles
; CHECK:       ret void
define void @zero_cost_segments() {
entry:
  %p = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3969)
  br label %next
next:
  ret void
}

; A branch to a block other than the next one is a BRA (2).
; CHECK-LABEL: define void @taken_branch()
; CHECK:       entry:
; CHECK-NEXT:  %pic18.cycles = load i64
; CHECK-NEXT:  add i64 %pic18.cycles, 2
; CHECK:       far:
; CHECK-NEXT:  %pic18.cycles{{[0-9]+}} = load i64
; CHECK-NEXT:  add i64 %pic18.cycles{{[0-9]+}}, 1
define void @taken_branch() {
entry:
  br label %far
near:
  ret void
far:
  store i8 0, i8* @g
  ret void
}

; CHECK: declare hidden void @__pic18_sync() [[COLD:#[0-9]+]]
; CHECK: attributes [[COLD]] = { cold nounwind }
; CHECK: [[UNLIKELY]] = !{!"branch_weights", i32 1, i32 2000}
