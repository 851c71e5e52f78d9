// Self-programming: rewriting one fixed block of the firmware's own flash,
// page by page (the ATmega8's SPM, datasheet "Boot Loader Support").
//
// The firmware puts the one object that may be rewritten in the block with
// MCU_FLASH_BLOCK (at most one object: vision_fw's colour LUT). On the AVR
// the block is the section .flash_block at a fixed, page-aligned address
// and size that the image's link line sets (mk/avr.mk), and SPM runs only
// from the boot section (ATmega8: the last 256 B, 0x1F00): the routine
// there (mcu/avr/boot_spm.S) erases and writes a page only when it lies in
// the block, whatever address it is given, so the firmware can never be
// overwritten. On the host the block is each simulated MCU's own copy of
// the object, kept across resets as flash is.
//
// The page buffer is the chip's own (no RAM): fill() it word by word, then
// program() the page. A page buffer word is written once between two
// program() calls (the chip cannot overwrite one); program() always leaves
// the buffer empty (0xFF), so program(nullptr) just empties it.
#pragma once
#include <stdint.h>
#include "port.hpp"

namespace mcu {
namespace self_program {

constexpr uint8_t kPageSize = 64;  // bytes a page (ATmega8: 32 words)

// Where to read the block's object with flash_read: on the AVR the object
// itself; on the host this MCU's copy (the object outside of an MCU).
const uint8_t* block(const uint8_t* object, uint16_t size);

// Word (address % kPageSize) / 2 of the page buffer, low byte first, as
// flash holds it. `address` is even.
void fill(const uint8_t* address, uint16_t word);

// Erases the page that holds `address` and writes the page buffer into it:
// true when done; false, flash unchanged, when the page is not in the
// block. Waits for an EEPROM write under way first (SPM cannot run during
// one); on the chip it takes some 9 ms with interrupts off.
bool program(const uint8_t* address);

// The checksum of the whole block as it is in flash: CRC-16/MCRF4XX (the
// CCITT polynomial x^16 + x^12 + x^5 + 1 reflected, 0x8408; initial value
// 0xFFFF; no final XOR; check value 0x6F91 for "123456789"), checksum_update
// a byte at a time from the first byte on. On the AVR it runs in the boot
// section, some 22 cycles a byte (2.8 ms for 2 KB).
uint16_t block_checksum();

// One byte into the checksum (avr-libc's _crc_ccitt_update, in C).
constexpr uint16_t kChecksumInit = 0xFFFF;
constexpr uint16_t checksum_update(uint16_t crc, uint8_t byte) {
  uint8_t x = static_cast<uint8_t>(byte ^ static_cast<uint8_t>(crc));
  x = static_cast<uint8_t>(x ^ static_cast<uint8_t>(x << 4));
  return static_cast<uint16_t>(((static_cast<uint16_t>(x) << 8) | (crc >> 8)) ^ static_cast<uint8_t>(x >> 4) ^
                               (static_cast<uint16_t>(x) << 3));
}

}  // namespace self_program
}  // namespace mcu
