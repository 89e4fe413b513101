; Costs charged for instruction patterns under the default profile (xc8-pro).
; Each function's segments are listed in order; CHECK-NOT guards that nothing
; else is charged.
; RUN: %opt -passes=pic18 -S %s | %FileCheck %s

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

@__pic18_sfr = external global [4096 x i8]
@flags = global i8 0
@w = global i16 0
@a = global i8 0
@b = global i8 0
@g64 = global i64 0
@table = global [4 x i16] zeroinitializer
@rom = constant i8 7

declare void @__pic18_nop()
declare void @__pic18_delay(i64)
declare void @__pic18_clrwdt()

; LATBbits.LATB2 = 1: BSF, 1 Tcy for the whole read-modify-write.
; CHECK-LABEL: define void @bsf(
; CHECK:       add i64 %pic18.cycles, 1
; CHECK-NEXT:  store i64
; CHECK-NOT:   %pic18.cycles
; CHECK:       call i8 @__pic18_sfr_read(i16 3978)
; CHECK-NOT:   %pic18.cycles
; CHECK:       call void @__pic18_sfr_write(i16 3978,
; CHECK-NOT:   %pic18.cycles
; CHECK:       ret void
define void @bsf() {
  %v = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3978)
  %s = or i8 %v, 4
  store volatile i8 %s, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3978)
  ret void
}

; BCF and BTG likewise.
; CHECK-LABEL: define void @bcf_btg(
; CHECK:       add i64 %pic18.cycles, 1
; CHECK:       call void @__pic18_sfr_write(i16 3998,
; CHECK:       add i64 %pic18.cycles{{[0-9]+}}, 1
; CHECK-NOT:   %pic18.cycles
; CHECK:       ret void
define void @bcf_btg() {
  %v = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3998)
  %c = and i8 %v, -5
  store volatile i8 %c, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3998)
  %u = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3979)
  %t = xor i8 %u, 1
  store volatile i8 %t, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3979)
  ret void
}

; LATCbits.LATC0 ^= 1 as clang expands it: two reads of LATC, and/or/xor.
; Still one BTG: the first read carries 1 Tcy, the rest is free.
; CHECK-LABEL: define void @btg_bitfield(
; CHECK:       add i64 %pic18.cycles, 1
; CHECK:       call i8 @__pic18_sfr_read(i16 3979)
; CHECK-NOT:   %pic18.cycles
; CHECK:       call i8 @__pic18_sfr_read(i16 3979)
; CHECK-NOT:   %pic18.cycles
; CHECK:       call void @__pic18_sfr_write(i16 3979,
; CHECK-NOT:   %pic18.cycles
; CHECK:       ret void
define void @btg_bitfield() {
  %1 = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3979)
  %2 = and i8 %1, 1
  %3 = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3979)
  %4 = and i8 %3, -2
  %5 = or i8 %4, %2
  %6 = xor i8 %5, 1
  store volatile i8 %6, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3979)
  ret void
}

; T0CONbits.T0PS = 3: a 3-bit field is MOVF, ANDLW, IORLW, MOVWF.
; CHECK-LABEL: define void @field_update(
; CHECK:       add i64 %pic18.cycles, 1
; CHECK:       call i8 @__pic18_sfr_read(i16 4053)
; CHECK-NEXT:  %pic18.cycles1 = load i64
; CHECK-NEXT:  add i64 %pic18.cycles1, 3
define void @field_update() {
  %1 = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4053)
  %2 = and i8 %1, -8
  %3 = or i8 %2, 3
  store volatile i8 %3, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4053)
  ret void
}

; Two bits: MOVLW + IORWF f,F: read 1 | or 1, in-place write 0.
; CHECK-LABEL: define void @two_bits(
; CHECK:       add i64 %pic18.cycles, 1
; CHECK:       call i8 @__pic18_sfr_read(i16 3978)
; CHECK-NEXT:  %pic18.cycles1 = load i64
; CHECK-NEXT:  add i64 %pic18.cycles1, 1
; CHECK-NOT:   %pic18.cycles
; CHECK:       ret void
define void @two_bits() {
  %v = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3978)
  %s = or i8 %v, 6
  store volatile i8 %s, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3978)
  ret void
}

; RAM: flags |= 8 is a BSF too; w += 1000 adds in place (2 + 2);
; a = b is MOVF + MOVWF. Total 1 + 4 + 2.
; CHECK-LABEL: define void @ram_updates(
; CHECK:       add i64 %pic18.cycles, 7
; CHECK-NOT:   %pic18.cycles
; CHECK:       ret void
define void @ram_updates() {
  %f = load i8, i8* @flags
  %f1 = or i8 %f, 8
  store i8 %f1, i8* @flags
  %x = load i16, i16* @w
  %x1 = add i16 %x, 1000
  store i16 %x1, i16* @w
  %y = load i8, i8* @b
  store i8 %y, i8* @a
  ret void
}

; TMR0L = 0 is CLRF (1); TMR0L = 5 is MOVLW + MOVWF (2).
; CHECK-LABEL: define void @constant_stores(
; CHECK:       add i64 %pic18.cycles, 1
; CHECK:       call void @__pic18_sfr_write(i16 4054, i8 0)
; CHECK:       add i64 %pic18.cycles{{[0-9]+}}, 2
; CHECK:       call void @__pic18_sfr_write(i16 4054, i8 5)
define void @constant_stores() {
  store volatile i8 0, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4054)
  store volatile i8 5, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 4054)
  ret void
}

; w = 0x0100: MOVLW + MOVWF for the high byte, CLRF for the low one.
; CHECK-LABEL: define void @mixed_constant(
; CHECK:       add i64 %pic18.cycles, 3
define void @mixed_constant() {
  store i16 256, i16* @w
  ret void
}

; if (PIR1bits.TMR1IF): the read is the BTFSS (1), the and/icmp are free,
; the branch 2.
; CHECK-LABEL: define void @bit_test_of_sfr(
; CHECK:       add i64 %pic18.cycles, 1
; CHECK:       call i8 @__pic18_sfr_read(i16 3998)
; CHECK-NEXT:  %pic18.cycles1 = load i64
; CHECK-NEXT:  add i64 %pic18.cycles1, 2
define void @bit_test_of_sfr() {
entry:
  %v = load volatile i8, i8* getelementptr inbounds ([4096 x i8], [4096 x i8]* @__pic18_sfr, i64 0, i64 3998)
  %b = and i8 %v, 1
  %c = icmp eq i8 %b, 0
  br i1 %c, label %yes, label %no
yes:
  ret void
no:
  ret void
}

; A bit of a computed value: BTFSx 1 + return byte 1.
; CHECK-LABEL: define i8 @bit_test_of_value(
; CHECK:       add i64 %pic18.cycles, 2
define i8 @bit_test_of_value(i8 %x) {
  %b = and i8 %x, 2
  %c = icmp ne i8 %b, 0
  %r = zext i1 %c to i8
  ret i8 %r
}

; Nop() is 1 Tcy and disappears; CLRWDT() 1; _delay(1000) 1000.
; CHECK-LABEL: define void @intrinsics(
; CHECK:       add i64 %pic18.cycles, 1003
; CHECK-NOT:   call void @__pic18_{{nop|clrwdt|delay}}
; CHECK:       ret void
define void @intrinsics() {
  call void @__pic18_nop()
  call void @__pic18_nop()
  call void @__pic18_clrwdt()
  call void @__pic18_delay(i64 1000)
  ret void
}

; A run-time delay starts a segment of its own, charging n cycles.
; CHECK-LABEL: define void @delay_n(
; CHECK:       add i64 %pic18.cycles, 2
; CHECK:       store i8 1, i8* @a
; CHECK-NEXT:  %pic18.cycles1 = load i64
; CHECK-NEXT:  [[NOW:%.*]] = add i64 %pic18.cycles1, %n
; CHECK-NEXT:  store i64 [[NOW]]
; CHECK-NOT:   call void @__pic18_delay
; CHECK:       ret void
define void @delay_n(i64 %n) {
  store i8 1, i8* @a
  call void @__pic18_delay(i64 %n)
  ret void
}

; 16-bit multiply 13, 32-bit division 1051, float add 330; + return bytes.
; CHECK-LABEL: define i16 @mul16(
; CHECK:       add i64 %pic18.cycles, 15
; CHECK-LABEL: define i32 @div32(
; CHECK:       add i64 %pic18.cycles, 1055
; CHECK-LABEL: define float @fadd(
; CHECK:       add i64 %pic18.cycles, 334
define i16 @mul16(i16 %x, i16 %y) {
  %p = mul i16 %x, %y
  ret i16 %p
}
define i32 @div32(i32 %x, i32 %y) {
  %q = udiv i32 %x, %y
  ret i32 %q
}
define float @fadd(float %x, float %y) {
  %s = fadd float %x, %y
  ret float %s
}

; Wider than 32 bits: twice add.32 (8), four times mul.32 (232); 8 bytes
; stored each time.
; CHECK-LABEL: define void @wide(
; CHECK:       add i64 %pic18.cycles, 256
define void @wide(i64 %x, i64 %y) {
  %s = add i64 %x, %y
  store i64 %s, i64* @g64
  %p = mul i64 %x, %y
  store i64 %p, i64* @g64
  ret void
}

; sign extension 2 per byte; 16-bit compare with a constant 2 + branch 2.
; CHECK-LABEL: define i16 @sext(
; CHECK:       add i64 %pic18.cycles, 4
; CHECK-LABEL: define void @cmp16(
; CHECK:       add i64 %pic18.cycles, 4
define i16 @sext(i8 %x) {
  %w = sext i8 %x to i16
  ret i16 %w
}
define void @cmp16(i16 %x) {
entry:
  %c = icmp ult i16 %x, 5000
  br i1 %c, label %lt, label %ge
lt:
  ret void
ge:
  ret void
}

; table[i]: index add 2 + scale by 2 (one 16-bit shift, 3); FSR access:
; 2 bytes + LFSR 2; return 2 bytes. A const object is read from ROM (7/byte).
; CHECK-LABEL: define i16 @indexed_load(
; CHECK:       add i64 %pic18.cycles, 11
; CHECK-LABEL: define i8 @rom_load(
; CHECK:       add i64 %pic18.cycles, 8
define i16 @indexed_load(i64 %i) {
  %p = getelementptr inbounds [4 x i16], [4 x i16]* @table, i64 0, i64 %i
  %v = load i16, i16* %p
  ret i16 %v
}
define i8 @rom_load() {
  %v = load i8, i8* @rom
  ret i8 %v
}

; A 4-case switch on a byte: 8 + ceil(2 * 3 / 2).
; CHECK-LABEL: define void @switch4(
; CHECK:       add i64 %pic18.cycles, 11
define void @switch4(i8 %x) {
entry:
  switch i8 %x, label %done [ i8 0, label %done
                              i8 1, label %done
                              i8 2, label %done
                              i8 3, label %done ]
done:
  ret void
}
