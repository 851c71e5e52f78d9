#include "colour_lut.hpp"

namespace vision_fw {
namespace {

// Coarse colour boxes on the nibbles (Cr and Cb are centred on 8, as the
// 8-bit samples on 128), checked in this order. A calibrated table from
// labelled images replaces them (issue 4: the LUT tool and bootloader).
constexpr uint8_t rule(uint8_t y, uint8_t cr, uint8_t cb) {
  return (y <= 2 && cr >= 6 && cr <= 9 && cb >= 6 && cb <= 9) ? kBlack
         : (y >= 11 && cr >= 7 && cr <= 9 && cb >= 7 && cb <= 9) ? kWhite
         : (cr >= 10 && cb >= 10)                 ? kMagenta
         : (cr >= 10 && cb <= 7)                  ? kOrange
         : (y >= 8 && cb <= 5 && cr >= 8)         ? kYellow
         : (y >= 8 && cb >= 9 && cr <= 5)         ? kCyan
         : (cb >= 10 && cr <= 7)                  ? kBlue
         : (y >= 3 && y <= 11 && cr <= 7 && cb <= 6) ? kGreen
                                                  : kUnknown;
}

constexpr Lut make_lut() {
  Lut lut{};
  for (uint16_t code = 0; code < kLutSize; ++code) {
    lut.entry[code] = rule(static_cast<uint8_t>(code >> 8), static_cast<uint8_t>((code >> 4) & 0x0F),
                           static_cast<uint8_t>(code & 0x0F));
  }
  return lut;
}

}  // namespace

// 64-byte aligned: one ATmega8 SPM page holds 64 entries, so the
// bootloader can rewrite it page by page.
__attribute__((aligned(64))) constexpr Lut kDefaultLut MCU_FLASH_FIRST = make_lut();

uint8_t default_class(uint8_t y_nibble, uint8_t cr_nibble, uint8_t cb_nibble) {
  return rule(y_nibble & 0x0F, cr_nibble & 0x0F, cb_nibble & 0x0F);
}

}  // namespace vision_fw
