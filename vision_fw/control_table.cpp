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

// check_write and read_into know the frames: vision.cpp.

}  // namespace vision_fw
