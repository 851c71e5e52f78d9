// A device's control table, declared once as data.
//
// Each device lists its registers in a .def file, one line a register:
//   DXL_REGISTER(address, name, size, access, area, initial, min, max)
// From that one list come the address constants, the table in flash (this
// header's Register), the compile-time checks below, the byte map the write
// path uses, the factory defaults, the EEPROM layout and the register map in
// docs/ (tools/regmap).
#pragma once
#include <stdint.h>

namespace dxl {

enum RegisterFlags : uint8_t { kReadable = 1, kWritable = 2, kEeprom = 4 };

// The tokens a .def line uses for access and area.
namespace def {
constexpr uint8_t R = kReadable;
constexpr uint8_t RW = kReadable | kWritable;
constexpr uint8_t EEPROM = kEeprom;
constexpr uint8_t RAM = 0;
}  // namespace def

struct Register {
  uint8_t address;
  uint8_t size;    // 1 or 2 bytes, low byte first; a read-only RAM block may be longer (a window)
  uint8_t flags;   // RegisterFlags
  uint16_t initial;
  uint16_t min;
  uint16_t max;
};

constexpr uint8_t kNoRegister = 0xFF;

// Register index of every address, kNoRegister for reserved ones.
template <uint8_t Size>
struct ByteMap {
  uint8_t index[Size];
};

template <uint8_t Size, uint8_t Count>
constexpr ByteMap<Size> make_byte_map(const Register (&registers)[Count]) {
  ByteMap<Size> map{};
  for (uint8_t a = 0; a < Size; ++a) map.index[a] = kNoRegister;
  for (uint8_t i = 0; i < Count; ++i)
    for (uint8_t b = 0; b < registers[i].size; ++b) map.index[registers[i].address + b] = i;
  return map;
}

// A write checked byte by byte (a small slave's write path: a table's
// option, ControlTable::byte_ranges()): for each address below `Size` its
// {min, max}, {1, 0} (no value) for a byte no write may touch. Exact when
// every writable register lies below Size and each 2-byte writable one
// takes any value (byte_ranges_are_exact).
template <uint8_t Size>
struct ByteRanges {
  uint8_t range[Size][2];
};

template <uint8_t Size, uint8_t Count>
constexpr ByteRanges<Size> make_byte_ranges(const Register (&registers)[Count]) {
  ByteRanges<Size> map{};
  for (uint8_t a = 0; a < Size; ++a) map.range[a][0] = 1, map.range[a][1] = 0;
  for (uint8_t i = 0; i < Count; ++i) {
    const Register& r = registers[i];
    if (!(r.flags & kWritable)) continue;
    for (uint8_t b = 0; b < r.size && r.address + b < Size; ++b) {
      map.range[r.address + b][0] = r.size == 1 ? static_cast<uint8_t>(r.min) : 0;
      map.range[r.address + b][1] = r.size == 1 ? static_cast<uint8_t>(r.max) : 0xFF;
    }
  }
  return map;
}

// With ByteRanges, the factory defaults as an image of the first Size
// bytes: every setting's (writable or EEPROM) initial value, 0 elsewhere.
template <uint8_t Size>
struct DefaultImage {
  uint8_t value[Size];
};
template <uint8_t Size, uint8_t Count>
constexpr DefaultImage<Size> make_default_image(const Register (&registers)[Count]) {
  DefaultImage<Size> image{};
  for (uint8_t i = 0; i < Count; ++i) {
    const Register& r = registers[i];
    if (!(r.flags & (kWritable | kEeprom))) continue;
    for (uint8_t b = 0; b < r.size && b < 2 && r.address + b < Size; ++b)
      image.value[r.address + b] = static_cast<uint8_t>(r.initial >> (8 * b));
  }
  return image;
}

template <uint8_t Count>
constexpr bool byte_ranges_are_exact(const Register (&registers)[Count], uint8_t size) {
  for (uint8_t i = 0; i < Count; ++i) {
    const Register& r = registers[i];
    if (!(r.flags & kWritable)) continue;
    if (r.address + r.size > size) return false;
    if (r.size == 2 && (r.min != 0 || r.max != 0xFFFF)) return false;
  }
  // The default image sets a byte when it is below the EEPROM size or
  // writable: every setting, and no measurement (read-only RAM).
  for (uint8_t i = 0; i < Count; ++i) {
    const Register& r = registers[i];
    if ((r.flags & kEeprom) && !(r.flags & kWritable) && r.address + r.size > size) return false;
  }
  return true;
}

// True when the registers are sorted, do not overlap, fit in `size`, are 1
// or 2 bytes (or a read-only RAM block: a window the device fills itself,
// one row instead of one a byte), keep EEPROM below `eeprom_size` and RAM
// above it, and every initial value lies within its range.
template <uint8_t Count>
constexpr bool table_is_well_formed(const Register (&registers)[Count], uint8_t size, uint8_t eeprom_size) {
  unsigned next_free = 0;
  for (uint8_t i = 0; i < Count; ++i) {
    const Register& r = registers[i];
    bool block = (r.flags & (kWritable | kEeprom)) == 0 && r.size > 2;
    if (r.size == 0 || (r.size > 2 && !block)) return false;
    if (block && (r.initial != 0 || r.min != 0 || r.max != 0)) return false;
    if (r.address < next_free) return false;
    if (r.address + r.size > size) return false;
    bool in_eeprom = (r.flags & kEeprom) != 0;
    if (in_eeprom != (r.address + r.size <= eeprom_size)) return false;
    if ((r.flags & kWritable) && (r.initial < r.min || r.initial > r.max)) return false;
    if (r.size == 1 && (r.initial > 0xFF || r.max > 0xFF)) return false;
    next_free = r.address + r.size;
  }
  return true;
}

// A fingerprint of the layout: stored EEPROM written by a firmware with
// another table is not loaded.
template <uint8_t Count>
constexpr uint16_t table_layout_version(const Register (&registers)[Count]) {
  uint16_t h = 0x5A17;
  for (uint8_t i = 0; i < Count; ++i) {
    const Register& r = registers[i];
    uint16_t words[5] = {static_cast<uint16_t>(r.address | (r.size << 8)), r.flags, r.initial, r.min, r.max};
    for (uint16_t w : words) h = static_cast<uint16_t>((h ^ w) * 0x2F1Du + 0x3B);
  }
  return h;
}

}  // namespace dxl

// How a device turns its .def list into its table type: see
// servo_fw/control_table.hpp for the pattern.
