#include "colour_lut.hpp"

#include "lut_checksum.hpp"

namespace vision_fw {
namespace {

// Coarse colour boxes on the nibbles (Cr and Cb are centred on 8, as the
// 8-bit samples on 128), checked in this order. A calibrated table from
// labelled images replaces them (issue 4: the LUT tool and bootloader).
// Every Y bound falls between the pairs (2k, 2k + 1): the module's folded
// table (kDefaultFlashLut) classifies as this one.
constexpr uint8_t rule(uint8_t y, uint8_t cr, uint8_t cb) {
  return (y <= 3 && cr >= 6 && cr <= 9 && cb >= 6 && cb <= 9) ? kBlack
         : (y >= 10 && cr >= 7 && cr <= 9 && cb >= 7 && cb <= 9) ? kWhite
         : (cr >= 10 && cb >= 10)                 ? kMagenta
         : (cr >= 10 && cb <= 7)                  ? kOrange
         : (y >= 8 && cb <= 5 && cr >= 8)         ? kYellow
         : (y >= 8 && cb >= 9 && cr <= 5)         ? kCyan
         : (cb >= 10 && cr <= 7)                  ? kBlue
         : (y >= 2 && y <= 11 && cr <= 7 && cb <= 6) ? kGreen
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

constexpr FlashLut make_flash_lut() {
  FlashLut lut{};
  for (uint16_t index = 0; index < kFlashLutSize; ++index) {
    lut.entry[index] = rule(static_cast<uint8_t>((index >> 8) << 1), static_cast<uint8_t>((index >> 4) & 0x0F),
                            static_cast<uint8_t>(index & 0x0F));
  }
  return lut;
}

constexpr bool rule_is_foldable() {
  for (uint16_t code = 0; code < kLutSize; code = static_cast<uint16_t>(code + 0x200))
    for (uint16_t low = 0; low < 0x100; ++low) {
      uint16_t even = static_cast<uint16_t>(code | low);
      if (rule(static_cast<uint8_t>(even >> 8), static_cast<uint8_t>((low >> 4) & 0x0F), static_cast<uint8_t>(low & 0x0F)) !=
          rule(static_cast<uint8_t>((even >> 8) + 1), static_cast<uint8_t>((low >> 4) & 0x0F), static_cast<uint8_t>(low & 0x0F)))
        return false;
    }
  return true;
}
static_assert(rule_is_foldable(), "a Y bound of the default rule splits a pair: the module's table would differ");

}  // namespace

constexpr Lut kDefaultLut = make_lut();
// The flash block: 32 SPM pages, rewritten page by page by the LUT upload.
constexpr FlashLut kDefaultFlashLut MCU_FLASH_BLOCK = make_flash_lut();
#ifdef MCU_FLASH_BLOCK_SIZE
static_assert(sizeof(FlashLut) == MCU_FLASH_BLOCK_SIZE, "the LUT fills the image's flash block (mk/avr.mk)");
// READ Line's ZL is Cr << 4 | Cb with no carry into ZH (vision_fw/avr/camera.cpp).
static_assert((MCU_FLASH_BLOCK_START & 0xFF) == 0, "the LUT block is 256-byte aligned");
#endif

uint16_t default_flash_lut_checksum() {
  constexpr uint16_t checksum = lut_checksum(make_flash_lut());
  return checksum;
}

bool lut_is_foldable(const Lut& lut) {
  for (uint16_t code = 0; code < kLutSize; ++code)
    if (lut.entry[code] != lut.entry[code ^ 0x100]) return false;
  return true;
}

uint8_t default_class(uint8_t y_nibble, uint8_t cr_nibble, uint8_t cb_nibble) {
  return rule(y_nibble & 0x0F, cr_nibble & 0x0F, cb_nibble & 0x0F);
}

}  // namespace vision_fw
