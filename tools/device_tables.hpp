// The family's control tables on the PC, from the one declaration of each
// (servo_fw/control_table.def with the three boards' headers,
// io_fw/control_table.def, vision_fw/control_table.def): tools/regmap prints them as docs, tools/dxl
// reads and writes registers by name with them. Included by tools only
// (they build with servo_fw's board include path, the AX-12's as ::board).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "mcu/dxl/protocol.hpp"
#include "mcu/hal/gpio.hpp"
#include "servo_fw/control_table.hpp"  // the AX-12 board (the build's -I) as ::board
#include "io_fw/control_table.hpp"     // io_fw's one board, as io_fw::board
#include "vision_fw/control_table.hpp"

// The other boards' constants, each in its own namespace (their includes are
// already in, so only their constants land there).
namespace regmap_rx28 {
#include "servo_fw/boards/rx28/board.hpp"
}
namespace regmap_rx64 {
#include "servo_fw/boards/rx64/board.hpp"
}

namespace devtab {

struct Row {
  unsigned address;
  const char* name;
  unsigned size;
  uint8_t flags;  // dxl::kWritable, dxl::kEeprom
  long initial;
  long min;
  long max;
  const char* initial_text;
};

// The .def expanded once per board: `board::` resolves to the board's namespace.
#define REGMAP_ROW(address, name, size, access, area, initial, min, max) \
  {address, #name, size, static_cast<uint8_t>(access | area), static_cast<long>(initial), min, max, #initial},
namespace ax12 {
namespace board = ::board;
#include "tools/regmap_servo_rows.inc"
}  // namespace ax12
namespace rx28 {
namespace board = ::regmap_rx28::board;
#include "tools/regmap_servo_rows.inc"
}  // namespace rx28
namespace rx64 {
namespace board = ::regmap_rx64::board;
#include "tools/regmap_servo_rows.inc"
}  // namespace rx64
namespace io {
using namespace dxl::def;
using io_fw::kAnalogIn;
using io_fw::kDigitalIn;
using io_fw::kFirmwareVersion;
using io_fw::kModelNumber;
const Row kRows[] = {
#define DXL_REGISTER REGMAP_ROW
#include "io_fw/control_table.def"
#undef DXL_REGISTER
};
}  // namespace io
namespace vision {
using namespace dxl::def;
using vision_fw::kFirmwareVersion;
using vision_fw::kModelNumber;
using vision_fw::kRegions;
const Row kRows[] = {
#define DXL_REGISTER REGMAP_ROW
#include "vision_fw/control_table.def"
#undef DXL_REGISTER
};
}  // namespace vision
#undef REGMAP_ROW

static_assert(sizeof rx28::kRows == sizeof ax12::kRows && sizeof rx64::kRows == sizeof ax12::kRows, "one table");

// A device the tools know, by the model number at address 0.
struct Device {
  const char* name;
  uint16_t model;
  const Row* rows;
  size_t count;
  unsigned table_size;  // bytes, the whole control table
  unsigned max_read;    // data bytes one READ may ask for
};

template <size_t N>
constexpr size_t count_of(const Row (&)[N]) {
  return N;
}

const Device kDevices[] = {
    {"AX-12 (servo_fw)", ::board::kModelNumber, ax12::kRows, count_of(ax12::kRows), servo_fw::ControlTable::kSize,
     dxl::kMaxReadLength},
    {"RX-28 (servo_fw)", regmap_rx28::board::kModelNumber, rx28::kRows, count_of(rx28::kRows),
     servo_fw::ControlTable::kSize, dxl::kMaxReadLength},
    {"RX-64 (servo_fw)", regmap_rx64::board::kModelNumber, rx64::kRows, count_of(rx64::kRows),
     servo_fw::ControlTable::kSize, dxl::kMaxReadLength},
    {"FUmanoid IO board (io_fw)", io_fw::kModelNumber, io::kRows, count_of(io::kRows), io_fw::ControlTable::kSize,
     dxl::kMaxReadLength},
    {"FUmanoid vision module (vision_fw)", vision_fw::kModelNumber, vision::kRows, count_of(vision::kRows),
     vision_fw::ControlTable::kSize, vision_fw::ControlTable::kMaxReadLength},
};

// The device of a model number, or null.
inline const Device* find_device(uint16_t model) {
  for (const Device& d : kDevices)
    if (d.model == model) return &d;
  return nullptr;
}

// A register of a device by its name (as in the .def: "goal_position"), or null.
inline const Row* find_register(const Device& device, const char* name) {
  for (size_t i = 0; i < device.count; ++i)
    if (std::strcmp(device.rows[i].name, name) == 0) return &device.rows[i];
  return nullptr;
}

}  // namespace devtab
