// The family's control tables on the PC, from the one declaration of each
// (servo_fw/control_table.def with the three boards' headers,
// io_fw/control_table.def, vision_fw/control_table.def): tools/regmap prints them as docs, tools/dxl
// reads and writes registers by name with them. Included by tools only
// (they build with servo_fw's board include path, the AX-12's as ::board).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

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
using vision_fw::kCameraLastRegister;
using vision_fw::kFirmwareVersion;
using vision_fw::kModelNumber;
using Image = vision_fw::GridImage;
const Row kRows[] = {
#define DXL_REGISTER REGMAP_ROW
#include "vision_fw/control_table.def"
#undef DXL_REGISTER
};
}  // namespace vision
// The edges image (vision_fw_edges): the same table, its rows' values.
namespace vision_edges {
using namespace dxl::def;
using vision_fw::kCameraLastRegister;
using vision_fw::kFirmwareVersion;
using vision_fw::kModelNumber;
using Image = vision_fw::EdgesImage;
const Row kRows[] = {
#define DXL_REGISTER REGMAP_ROW
#include "vision_fw/control_table.def"
#undef DXL_REGISTER
};
}  // namespace vision_edges
#undef REGMAP_ROW

static_assert(sizeof rx28::kRows == sizeof ax12::kRows && sizeof rx64::kRows == sizeof ax12::kRows, "one table");

// How a register's value reads, as its row in the register map says
// (tools/regmap's meanings: "int16, 0.01 deg", "bit 10 = CW"). Registers
// without a format are plain unsigned counts.
enum class Kind : uint8_t {
  kUnsigned,
  kInt16,         // two's complement (io_fw's pitch, roll and rates)
  kDirectionBit,  // bits 0-9 the magnitude, bit 10 set = CW (the AX-12's speed and load): CW negative
};
struct Format {
  const char* name;  // the register
  Kind kind;
  double scale;      // a count in `unit`
  const char* unit;
};

const Format kServoFormats[] = {
    {"return_delay_time", Kind::kUnsigned, 2, "us"},
    {"cw_angle_limit", Kind::kUnsigned, 300.0 / 1023, "deg"},
    {"ccw_angle_limit", Kind::kUnsigned, 300.0 / 1023, "deg"},
    {"highest_limit_temperature", Kind::kUnsigned, 1, "degC"},
    {"lowest_limit_voltage", Kind::kUnsigned, 0.1, "V"},
    {"highest_limit_voltage", Kind::kUnsigned, 0.1, "V"},
    {"max_torque", Kind::kUnsigned, 100.0 / 1023, "%"},
    {"goal_position", Kind::kUnsigned, 300.0 / 1023, "deg"},
    {"moving_speed", Kind::kUnsigned, 0.111, "rpm"},
    {"torque_limit", Kind::kUnsigned, 100.0 / 1023, "%"},
    {"present_position", Kind::kUnsigned, 300.0 / 1023, "deg"},
    {"present_speed", Kind::kDirectionBit, 0.111, "rpm"},
    {"present_load", Kind::kDirectionBit, 100.0 / 1023, "%"},
    {"present_voltage", Kind::kUnsigned, 0.1, "V"},
    {"present_temperature", Kind::kUnsigned, 1, "degC"},
};
const Format kIoFormats[] = {
    {"return_delay_time", Kind::kUnsigned, 2, "us"},
    {"pitch", Kind::kInt16, 0.01, "deg"},
    {"roll", Kind::kInt16, 0.01, "deg"},
    {"pitch_rate", Kind::kInt16, 0.1, "deg/s"},
    {"roll_rate", Kind::kInt16, 0.1, "deg/s"},
};

// A device the tools know, by the model number at address 0.
struct Device {
  const char* name;
  uint16_t model;
  const Row* rows;
  size_t count;
  unsigned table_size;  // bytes, the whole control table
  const Format* formats;
  size_t format_count;
  unsigned max_read;    // data bytes one READ may ask for
};

template <class T, size_t N>
constexpr size_t count_of(const T (&)[N]) {
  return N;
}

const Device kDevices[] = {
    {"AX-12 (servo_fw)", ::board::kModelNumber, ax12::kRows, count_of(ax12::kRows), servo_fw::ControlTable::kSize,
     kServoFormats, count_of(kServoFormats), dxl::kMaxReadLength},
    {"RX-28 (servo_fw)", regmap_rx28::board::kModelNumber, rx28::kRows, count_of(rx28::kRows),
     servo_fw::ControlTable::kSize, kServoFormats, count_of(kServoFormats), dxl::kMaxReadLength},
    {"RX-64 (servo_fw)", regmap_rx64::board::kModelNumber, rx64::kRows, count_of(rx64::kRows),
     servo_fw::ControlTable::kSize, kServoFormats, count_of(kServoFormats), dxl::kMaxReadLength},
    {"FUmanoid IO board (io_fw)", io_fw::kModelNumber, io::kRows, count_of(io::kRows), io_fw::ControlTable::kSize,
     kIoFormats, count_of(kIoFormats), dxl::kMaxReadLength},
    {"FUmanoid vision module (vision_fw)", vision_fw::kModelNumber, vision::kRows, count_of(vision::kRows),
     vision_fw::ControlTable::kSize, nullptr, 0, vision_fw::ControlTable::kMaxReadLength},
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

// The format of a device's register, or null (a plain count).
inline const Format* find_format(const Device& device, const char* name) {
  for (size_t i = 0; i < device.format_count; ++i)
    if (std::strcmp(device.formats[i].name, name) == 0) return &device.formats[i];
  return nullptr;
}

// A register's value from its bytes (low byte first), signed as its format says.
inline long value_of(const Device& device, const Row& row, const uint8_t* bytes) {
  const long raw = row.size == 2 ? bytes[0] | (bytes[1] << 8) : bytes[0];
  const Format* f = find_format(device, row.name);
  if (f && f->kind == Kind::kInt16) return raw >= 0x8000 ? raw - 0x10000 : raw;
  if (f && f->kind == Kind::kDirectionBit) return (raw & 0x400) ? -(raw & 0x3FF) : (raw & 0x3FF);
  if (row.min < 0 && raw >= (row.size == 2 ? 0x8000 : 0x80)) return raw - (row.size == 2 ? 0x10000 : 0x100);
  return raw;
}

// The value in its unit, for people: "-1.52 deg", "29.3 % CW (raw 1324)";
// empty for a plain count.
inline std::string unit_text(const Device& device, const Row& row, const uint8_t* bytes) {
  const Format* f = find_format(device, row.name);
  if (!f) return "";
  const long value = value_of(device, row, bytes);
  char text[64];
  if (f->kind == Kind::kDirectionBit) {
    const long raw = bytes[0] | (bytes[1] << 8);
    std::snprintf(text, sizeof text, "%.1f %s %s, raw %ld", std::labs(value) * f->scale, f->unit,
                  value < 0 ? "CW" : "CCW", raw);
  } else {
    const double x = value * f->scale;
    std::snprintf(text, sizeof text, f->scale >= 1 ? "%.0f %s" : f->scale >= 0.05 ? "%.1f %s" : "%.2f %s", x, f->unit);
  }
  return text;
}

}  // namespace devtab
