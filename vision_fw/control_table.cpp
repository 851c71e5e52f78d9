#include "control_table.hpp"

#include "mcu/dxl/protocol.hpp"
#include "mcu/dxl/slave.hpp"
#include "mcu/hal/system.hpp"

namespace vision_fw {

#define DXL_TABLE_DEF "vision_fw/control_table.def"
#include "mcu/dxl/define_table.inc"

static_assert(reg::results + kWindowSize == ControlTable::kSize, "the window ends the table");

// Only the registers below the window are stored (kStorageSize): every one
// the write path and the factory defaults touch must be among them.
constexpr bool settings_are_stored() {
  for (const ::dxl::Register& r : kRegisters)
    if ((r.flags & (::dxl::kWritable | ::dxl::kEeprom)) && r.address + r.size > ControlTable::kStorageSize) return false;
  return true;
}
static_assert(settings_are_stored(), "a writable register in the window");

namespace {
constexpr ::dxl::ByteRanges<ControlTable::kByteRangesSize> kByteRanges MCU_FLASH =
    ::dxl::make_byte_ranges<ControlTable::kByteRangesSize>(kRegisters);
static_assert(::dxl::byte_ranges_are_exact(kRegisters, ControlTable::kByteRangesSize),
              "a write checked byte by byte is checked as register by register");
constexpr ::dxl::DefaultImage<ControlTable::kByteRangesSize> kDefaultImage MCU_FLASH =
    ::dxl::make_default_image<ControlTable::kByteRangesSize>(kRegisters);
}  // namespace
const uint8_t* ControlTable::byte_ranges() { return &kByteRanges.range[0][0]; }
const uint8_t* ControlTable::default_image() { return kDefaultImage.value; }

// check_write and read_into know the frames: vision.cpp.

}  // namespace vision_fw
