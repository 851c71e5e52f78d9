// The LUT upload's checksum (docs/vision_fw.md, "The LUT upload"): the
// flash block's, CRC-16/MCRF4XX (mcu/hal/self_program.hpp, where the
// module computes it: in its boot section) over the 2048 entries in order.
// lut_tool and the tests compute it with this function.
#pragma once
#include <stdint.h>
#include "colour_lut.hpp"
#include "mcu/hal/self_program.hpp"

namespace vision_fw {

constexpr uint16_t checksum_of_check_string() {
  uint16_t crc = mcu::self_program::kChecksumInit;
  for (const char* c = "123456789"; *c; ++c) crc = mcu::self_program::checksum_update(crc, static_cast<uint8_t>(*c));
  return crc;
}
static_assert(checksum_of_check_string() == 0x6F91, "CRC-16/MCRF4XX's check value");

constexpr uint16_t lut_checksum(const FlashLut& lut) {
  uint16_t crc = mcu::self_program::kChecksumInit;
  for (uint16_t i = 0; i < kFlashLutSize; ++i) crc = mcu::self_program::checksum_update(crc, lut.entry[i]);
  return crc;
}

}  // namespace vision_fw
