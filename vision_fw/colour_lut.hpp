// The colour classes and the 12-bit colour look-up table (thesis 10.2 and
// table 10.2): only the 4 MSBs of each camera byte are wired, so a pixel is
// three nibbles Y, Cr, Cb; together a 12-bit code that addresses a
// 4096-entry table of colour classes in flash (half of the ATmega8's 8 KB).
#pragma once
#include <stdint.h>
#include "mcu/hal/system.hpp"

namespace vision_fw {

// The object codes of table 10.2. A LUT entry is a byte (up to 255 colour
// sets, thesis 10); the algorithms use codes 1..kColourCount-1 and ignore 0.
enum Colour : uint8_t {
  kUnknown = 0,
  kOrange = 1,  // the ball ("red" in table 10.2)
  kYellow = 2,  // yellow goal
  kBlue = 3,    // blue goal
  kGreen = 4,   // field
  kWhite = 5,   // lines
  kBlack = 6,   // robots
  kCyan = 7,    // team marker
  kMagenta = 8, // team marker
  kColourCount = 9,
};

constexpr uint16_t kLutSize = 4096;

// The 12-bit code: Y in bits 11..8, Cr in 7..4, Cb in 3..0.
inline uint16_t colour_code(uint8_t y_nibble, uint8_t cr_nibble, uint8_t cb_nibble) {
  return static_cast<uint16_t>(((y_nibble & 0x0F) << 8) | ((cr_nibble & 0x0F) << 4) | (cb_nibble & 0x0F));
}
// The same from full 8-bit samples (what the camera sends; the port sees
// only the upper nibble of each).
inline uint16_t colour_code_of_bytes(uint8_t y, uint8_t cr, uint8_t cb) {
  return colour_code(static_cast<uint8_t>(y >> 4), static_cast<uint8_t>(cr >> 4), static_cast<uint8_t>(cb >> 4));
}

// The class of a code in a LUT that lives in flash (MCU_FLASH); on the host
// any array of kLutSize bytes.
inline uint8_t lut_class(const uint8_t* lut, uint16_t code) {
  return mcu::flash_read(&lut[code & (kLutSize - 1)]);
}

// A whole table: entry[colour_code(...)] is the class.
struct Lut {
  uint8_t entry[kLutSize];
};

// The built-in table: coarse boxes in nibble space, made at compile time
// (colour_lut.cpp); the host's tools and its build of the firmware use it.
extern const Lut kDefaultLut;

// The module's table in flash holds 2048 entries, not 4096: with the bus
// slave the ATmega8's 8 KB have no room for a 4 KB table (docs/vision_fw.md,
// "RAM and flash"), so Y's lowest bit is dropped, 8 luma levels x 16 x 16.
// A 4096-entry table that gives both Y of every pair (2k, 2k + 1) the same
// class (lut_is_foldable) classifies exactly as its folded form.
constexpr uint16_t kFlashLutSize = 2048;
inline uint16_t flash_lut_index(uint16_t code) {
  return static_cast<uint16_t>(((code >> 1) & 0x0700) | (code & 0x00FF));
}
struct FlashLut {
  uint8_t entry[kFlashLutSize];
};
// kDefaultLut folded, 256-byte aligned (READ Line needs it; an SPM page holds 64 entries).
extern const FlashLut kDefaultFlashLut MCU_FLASH;
inline uint8_t flash_lut_class(const uint8_t* lut, uint16_t code) {
  return mcu::flash_read(&lut[flash_lut_index(code)]);
}
bool lut_is_foldable(const Lut& lut);

// The rule kDefaultLut is made of, for one code (host tools and tests).
uint8_t default_class(uint8_t y_nibble, uint8_t cr_nibble, uint8_t cb_nibble);

}  // namespace vision_fw
