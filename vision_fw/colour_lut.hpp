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

// The firmware's built-in table, until the bootloader writes a calibrated
// one: coarse boxes in nibble space, made at compile time (colour_lut.cpp).
extern const Lut kDefaultLut MCU_FLASH_FIRST;

// The rule kDefaultLut is made of, for one code (host tools and tests).
uint8_t default_class(uint8_t y_nibble, uint8_t cr_nibble, uint8_t cb_nibble);

}  // namespace vision_fw
