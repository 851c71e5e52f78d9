; The boot section's SPM routines (mcu/hal/self_program.hpp): the only code
; of the image that runs SPM, which the ATmega8 executes only from its boot
; section (BOOTSZ 11: the last 128 words, 0x1F00; linked there by the
; section .boot, mk/avr.mk). The block it may rewrite is fixed at assembly
; time: [MCU_FLASH_BLOCK_START, + MCU_FLASH_BLOCK_SIZE), page-aligned, from
; the image's make line; every other page is refused. Datasheet: "Boot
; Loader Support - Read-While-Write Self-Programming", "Performing a Page
; Write", the SPM timed sequence (SPMCR written, spm within 4 cycles, so
; interrupts are off) and RWWSRE after a write (the vectors live in the
; application section, so interrupts stay off until the RWW section reads
; again).
#include <avr/io.h>

#if !defined(MCU_FLASH_BLOCK_START) || !defined(MCU_FLASH_BLOCK_SIZE)
#error "MCU_FLASH_BLOCK_START and MCU_FLASH_BLOCK_SIZE: the writable block (mk/avr.mk)"
#endif
#if (MCU_FLASH_BLOCK_START % SPM_PAGESIZE) || (MCU_FLASH_BLOCK_SIZE % SPM_PAGESIZE)
#error "the writable block is not page-aligned"
#endif
#define BOOT_SECTION_START 0x1F00   /* ATmega8, BOOTSZ 11 */
#if MCU_FLASH_BLOCK_START + MCU_FLASH_BLOCK_SIZE > BOOT_SECTION_START
#error "the writable block reaches into the boot section"
#endif

    .section .boot,"ax",@progbits

; void mcu_boot_fill(uint16_t address /* r25:r24 */, uint16_t word /* r23:r22 */)
; Word address[5:1] of the page buffer.
    .global mcu_boot_fill
mcu_boot_fill:
    movw r30, r24
    movw r0, r22
6:  sbic _SFR_IO_ADDR(EECR), EEWE      ; no SPM while the EEPROM writes (datasheet)
    rjmp 6b
    in r19, _SFR_IO_ADDR(SREG)
    cli
    ldi r18, (1 << SPMEN)
    out _SFR_IO_ADDR(SPMCR), r18
    spm
    out _SFR_IO_ADDR(SREG), r19
    clr r1                            ; the compiler's zero register
    ret

; uint8_t mcu_boot_program(uint16_t address /* r25:r24 */)
; Erases and writes the page of `address` from the page buffer when the page
; lies in the block: 0; else 1, nothing erased or written. Either way the
; buffer is emptied and the RWW section readable again (RWWSRE).
    .global mcu_boot_program
mcu_boot_program:
    movw r30, r24
    andi r30, lo8(~(SPM_PAGESIZE - 1)) ; the page's first byte
1:  sbic _SFR_IO_ADDR(EECR), EEWE      ; no SPM while the EEPROM writes, interrupts
    rjmp 1b                           ; still on (the one EEPROM writer is the main loop)
    in r19, _SFR_IO_ADDR(SREG)
    cli
    ldi r24, 1                        ; refused, until the page is checked
    movw r26, r30
    subi r26, lo8(MCU_FLASH_BLOCK_START)
    sbci r27, hi8(MCU_FLASH_BLOCK_START)
    brcs 2f                           ; below the block
    cpi r26, lo8(MCU_FLASH_BLOCK_SIZE)
    ldi r18, hi8(MCU_FLASH_BLOCK_SIZE)
    cpc r27, r18
    brcc 2f                           ; past it
    ldi r18, (1 << PGERS) | (1 << SPMEN)
    rcall 3f
    ldi r18, (1 << PGWRT) | (1 << SPMEN)
    rcall 3f
    clr r24                           ; written
2:  ldi r18, (1 << RWWSRE) | (1 << SPMEN)
    rcall 3f
    out _SFR_IO_ADDR(SREG), r19
    ret
; SPM with SPMCR = r18, then wait for it to end (SPMEN cleared).
3:  out _SFR_IO_ADDR(SPMCR), r18
    spm
4:  in r18, _SFR_IO_ADDR(SPMCR)
    sbrc r18, SPMEN
    rjmp 4b
    ret

; uint16_t mcu_boot_block_checksum(void): the block's CRC-16/MCRF4XX
; (mcu/hal/self_program.hpp: polynomial 0x1021 reflected, initial 0xFFFF),
; a byte at a time as avr-libc's _crc_ccitt_update: 22 cycles a byte.
    .global mcu_boot_block_checksum
mcu_boot_block_checksum:
    ldi r30, lo8(MCU_FLASH_BLOCK_START)
    ldi r31, hi8(MCU_FLASH_BLOCK_START)
    ldi r24, 0xFF
    ldi r25, 0xFF
5:  lpm r22, Z+
    eor r24, r22
    mov r0, r24
    swap r24
    andi r24, 0xF0
    eor r24, r0
    mov r0, r25
    mov r25, r24
    swap r24
    andi r24, 0x0F
    eor r0, r24
    lsr r24
    eor r25, r24
    eor r24, r25
    lsl r24
    lsl r24
    lsl r24
    eor r24, r0
    cpi r30, lo8(MCU_FLASH_BLOCK_START + MCU_FLASH_BLOCK_SIZE)
    ldi r18, hi8(MCU_FLASH_BLOCK_START + MCU_FLASH_BLOCK_SIZE)
    cpc r31, r18
    brne 5b
    ret
