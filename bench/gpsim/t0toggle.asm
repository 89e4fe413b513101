; Benchmark workload "idle": Timer0 overflows every 256 Tcy; the high-priority ISR toggles
; RC0 and counts the overflows in a 32-bit RAM counter; the main loop does nothing.
; Assemble: gpasm -p18f258 t0toggle.asm
; With BUSY defined (t0toggle_busy.asm) the main loop does ALU work instead of idling.

        include <p18f258.inc>
        errorlevel -302                 ; SFRs are in the access bank: no BSR to check

        CONFIG  OSC = HS, OSCS = OFF, PWRT = ON, BOR = OFF, WDT = OFF, LVP = OFF

; Access RAM, so that neither the ISR nor the loop needs BSR.
        cblock  0x00
        count0, count1, count2, count3  ; Timer0 overflows, little endian
        work0, work1, work2, work3      ; busy loop iterations, little endian
        mix                             ; busy loop ALU result
        endc

        org     0x0000
        goto    start

; IPEN = 0 (reset value): every interrupt vectors here and the shadow registers hold
; WREG, STATUS and BSR, which RETFIE FAST restores.
        org     0x0008
isr:
        bcf     INTCON, TMR0IF, ACCESS
        btg     LATC, 0, ACCESS
        incf    count0, F, ACCESS
        movlw   0
        addwfc  count1, F, ACCESS
        addwfc  count2, F, ACCESS
        addwfc  count3, F, ACCESS
        retfie  FAST

start:
        clrf    count0, ACCESS
        clrf    count1, ACCESS
        clrf    count2, ACCESS
        clrf    count3, ACCESS
        bcf     LATC, 0, ACCESS
        bcf     TRISC, 0, ACCESS        ; RC0 output
        clrf    TMR0L, ACCESS
        ; TMR0ON, 8-bit, internal clock (Tcy), PSA = 1: no prescaler, overflow every 256 Tcy.
        movlw   b'11001000'
        movwf   T0CON, ACCESS
        bcf     INTCON, TMR0IF, ACCESS
        bsf     INTCON, TMR0IE, ACCESS
        bsf     INTCON, GIE, ACCESS

  ifdef BUSY
        clrf    work0, ACCESS
        clrf    work1, ACCESS
        clrf    work2, ACCESS
        clrf    work3, ACCESS
        clrf    mix, ACCESS
busy:                                   ; 12 Tcy per iteration
        incf    work0, F, ACCESS
        movlw   0
        addwfc  work1, F, ACCESS
        addwfc  work2, F, ACCESS
        addwfc  work3, F, ACCESS
        movf    work0, W, ACCESS
        xorwf   mix, F, ACCESS
        rlncf   mix, F, ACCESS
        addwf   mix, F, ACCESS
        swapf   mix, F, ACCESS
        bra     busy
  else
idle:
        bra     idle
  endif

        end
