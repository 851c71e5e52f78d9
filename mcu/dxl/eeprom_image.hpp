// The EEPROM area of a small slave's control table, kept across resets as a
// raw image (docs/bus.md "The EEPROM area as an image"): the area's
// Table::kEepromSize bytes at Table::kEepromBase, then a check byte over
// them. For a table with ByteRanges (table.hpp): at load every byte a write
// may set must lie in its byte range - the write path's own check - and the
// check byte must hold, or the caller keeps the factory defaults (an erased
// or corrupt EEPROM boots as a new chip does). Saved by the main loop, a
// byte at a time as the EEPROM is ready (8.5 ms a byte on the ATmega8, in
// the background; bytes that hold their value already are not rewritten),
// the check byte last; never from an interrupt.
//
// Leaner than EepromStore (one copy, no sequence, 2 B of RAM, no registers'
// table), and less safe: a power cut during a save (8.5 ms a byte changed)
// leaves an image whose check fails, so the next reset brings the factory
// defaults, not the settings before. The check's seed holds the area's
// size; an image of a table that puts other registers there passes only
// with values in the new registers' ranges.
#pragma once
#include <stdint.h>
#include "../hal/eeprom.hpp"
#include "../hal/system.hpp"

namespace dxl {

template <class Table>
class EepromImage {
 public:
  static constexpr uint8_t kSize = Table::kEepromSize;
  static constexpr uint16_t kBase = Table::kEepromBase;
  static_assert(kSize <= Table::kByteRangesSize, "every byte of the area has its range");
  static constexpr uint8_t kSeed = static_cast<uint8_t>(0xA5 ^ kSize);
  static uint8_t fold(uint8_t check, uint8_t byte) { return static_cast<uint8_t>((check << 1 | check >> 7) + byte); }
  // The check byte of the area's kSize bytes, as a save writes it after
  // them (the tests' images; the firmware folds byte by byte).
  static uint8_t check_of(const uint8_t* area) {
    uint8_t check = kSeed;
    for (uint8_t a = 0; a < kSize; ++a) check = fold(check, area[a]);
    return check;
  }

  // At reset, after the factory defaults: the stored settings into `regs`
  // (every byte a write may set; the read-only ones stay the firmware's).
  // False when the image fails its check or a byte its range: `regs` may
  // then hold some of it, and the caller puts the defaults back.
  __attribute__((noinline)) static bool load(uint8_t* regs) {
    uint8_t check = kSeed;
    uint8_t a = 0;
    for (; a < kSize; ++a) {
      uint8_t v = mcu::eeprom::read(static_cast<uint16_t>(kBase + a));
      check = fold(check, v);
      const uint8_t* range = Table::byte_ranges() + 2 * a;
      uint8_t low = mcu::flash_read(&range[0]);
      uint8_t high = mcu::flash_read(&range[1]);
      if (low > high) continue;  // no write sets it
      if (v < low || v > high) return false;
      regs[a] = v;
    }
    return check == mcu::eeprom::read(static_cast<uint16_t>(kBase + a));
  }

  // Starts a save of the area (again from its first byte when one runs).
  void save() {
    left_ = kSize + 1;
    check_ = kSeed;
  }
  bool saving() const { return left_ != 0; }

  // The main loop's share: the next bytes, as far as the EEPROM is ready.
  // Each byte of `regs` is read once, and the check is of the bytes stored.
  __attribute__((noinline)) void poll(const uint8_t* regs) {
    while (left_ != 0 && !mcu::eeprom::busy()) {
      uint8_t a = static_cast<uint8_t>(kSize + 1 - left_);
      uint8_t v = check_;
      if (--left_ != 0) {
        v = regs[a];
        check_ = fold(check_, v);
      }
      uint16_t at = static_cast<uint16_t>(kBase + a);
      if (mcu::eeprom::read(at) != v) mcu::eeprom::write(at, v);
    }
  }

 private:
  uint8_t left_;   // bytes still to save, the check byte's included
  uint8_t check_;  // the check of the bytes saved so far
};

}  // namespace dxl
