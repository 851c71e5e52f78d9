#include "lut_upload.hpp"

#include "control_table.hpp"
#include "mcu/dxl/protocol.hpp"
#include "mcu/hal/eeprom.hpp"
#include "mcu/hal/system.hpp"

namespace vision_fw {
namespace {

static_assert(kLutPages == 32 && kLutPageSize == 64, "control_table.def's lut_page and lut_offset ranges");
static_assert(reg::lut_data == reg::lut_offset + 1 && reg::lut_data_2 == reg::lut_data + 2, "one WRITE");


}  // namespace

MCU_BOOT_SPARE void lut_init(uint8_t* regs) {
  uint16_t crc = mcu::self_program::block_checksum();
  uint16_t stored = static_cast<uint16_t>(mcu::eeprom::read(kLutChecksumEeprom) |
                                          mcu::eeprom::read(kLutChecksumEeprom + 1) << 8);
  regs[reg::lut_status] = crc == stored || crc == default_flash_lut_checksum() ? kLutValid : kLutInvalid;
  regs[reg::lut_checksum] = static_cast<uint8_t>(crc);
  regs[reg::lut_checksum + 1] = static_cast<uint8_t>(crc >> 8);
}

uint8_t lut_write(LutUpload& upload, uint8_t* regs, uint8_t address, const uint8_t* data, uint8_t count) {
  if (address == reg::lut_page) {
    upload.filled = 0;
    upload.store = 0;  // an EEPROM write would empty the page buffer
    mcu::self_program::program(nullptr);  // refused: empties the buffer
    regs[reg::lut_status] = kLutLoading;
    return 0;
  }
  if (address == reg::lut_offset) {
    uint8_t offset = data[0];
    if (count != 1 + kLutDataBytes || regs[reg::lut_status] != kLutLoading || (offset & 3)) return dxl::kRangeError;
    if (static_cast<uint8_t>(offset + kLutDataBytes) == upload.filled) return 0;  // a retry: in already
    if (offset != upload.filled) return dxl::kRangeError;
    const uint8_t* page = lut_block() + static_cast<uint16_t>(regs[reg::lut_page]) * kLutPageSize;
    mcu::self_program::fill(page + offset, static_cast<uint16_t>(data[1] | data[2] << 8));
    mcu::self_program::fill(page + offset + 2, static_cast<uint16_t>(data[3] | data[4] << 8));
    upload.filled = static_cast<uint8_t>(offset + kLutDataBytes);
    if (upload.filled == kLutPageSize && !mcu::self_program::program(page)) return dxl::kRangeError;
    return 0;
  }
  if (address == reg::lut_checksum) {
    if (count != 2) return dxl::kRangeError;
    bool good = mcu::self_program::block_checksum() == static_cast<uint16_t>(data[0] | data[1] << 8);
    regs[reg::lut_status] = good ? kLutValid : kLutBadChecksum;
    upload.filled = kLutPageSize;
    upload.store = good ? 2 : 0;
  }
  return 0;
}

MCU_BOOT_SPARE void lut_service(LutUpload& upload, const uint8_t* regs) {
  if (upload.store == 0 || mcu::eeprom::busy()) return;
  --upload.store;
  mcu::eeprom::write(static_cast<uint16_t>(kLutChecksumEeprom + upload.store), regs[reg::lut_checksum + upload.store]);
}

}  // namespace vision_fw
