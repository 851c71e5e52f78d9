// mcu/dxl/table.hpp's compile-time checks of a control table: a read-only
// RAM block (a window, vision_fw's results) is one row, any other row is 1
// or 2 bytes; and the table-chosen sizes of dxl::Slave.
#include <gtest/gtest.h>

#include <algorithm>

#include "mcu/dxl/slave.hpp"
#include "mcu/dxl/table.hpp"
#include "vision_fw/control_table.hpp"

namespace {

using namespace dxl::def;

constexpr dxl::Register kWithWindow[] = {
    {0, 2, R | EEPROM, 0, 0, 0xFFFF}, {3, 1, RW | EEPROM, 1, 0, 253}, {8, 1, RW | RAM, 0, 0, 9}, {9, 20, R | RAM, 0, 0, 0}};
constexpr dxl::Register kWritableBlock[] = {{0, 2, R | EEPROM, 0, 0, 0xFFFF}, {8, 4, RW | RAM, 0, 0, 0}};
constexpr dxl::Register kEepromBlock[] = {{0, 4, R | EEPROM, 0, 0, 0}};
constexpr dxl::Register kBlockWithARange[] = {{0, 2, R | EEPROM, 0, 0, 0xFFFF}, {8, 4, R | RAM, 0, 0, 7}};
constexpr dxl::Register kPastTheEnd[] = {{0, 2, R | EEPROM, 0, 0, 0xFFFF}, {8, 24, R | RAM, 0, 0, 0}};

TEST(DxlTable, AReadOnlyRamBlockIsOneRowAndNothingElseIsLongerThanAWord) {
  static_assert(dxl::table_is_well_formed(kWithWindow, 29, 8), "a window");
  static_assert(!dxl::table_is_well_formed(kWritableBlock, 29, 8), "a writable block has no value to check");
  static_assert(!dxl::table_is_well_formed(kEepromBlock, 29, 8), "nor a stored one");
  static_assert(!dxl::table_is_well_formed(kBlockWithARange, 29, 8), "a block has no range");
  static_assert(!dxl::table_is_well_formed(kPastTheEnd, 29, 8), "it fits the table");
  constexpr auto map = dxl::make_byte_map<29>(kWithWindow);
  EXPECT_EQ(map.index[9], 3);
  EXPECT_EQ(map.index[28], 3);
  EXPECT_EQ(map.index[2], dxl::kNoRegister);
}

TEST(DxlTable, TheVisionModulesSlaveIsTheSmallOne) {
  using Slave = dxl::Slave<vision_fw::ControlTable>;
  static_assert(Slave::kMaxParams == 6 && Slave::kMaxReadLength == vision_fw::kWindowSize, "its table's sizes");
  static_assert(!Slave::kArmedAnswers, "answered once a packet is in");
  static_assert(Slave::kStorageSize == vision_fw::reg::results, "the window is not stored");
  static_assert(Slave::Packet::kCapacity == 6, "the parser's buffer");
  // The family's defaults for a table that names none.
  static_assert(dxl::max_params_of<int>(0) == dxl::kMaxParams, "default");
  EXPECT_LT(sizeof(Slave), 110u);  // 104: the 32-byte window (a grid row) in its answer
}

TEST(DxlTable, TheVisionModulesByteRangesCheckAsTheByteMapDoes) {
  // The small slave's write path (table.hpp ByteRanges) against the
  // family's register-by-register check: every WRITE of 1 and 2 bytes at
  // every address, every value of the first byte (the second 0, 1, 0x80,
  // 0xFF), the same verdict; and the default image sets what the registers'
  // defaults set.
  using T = vision_fw::ControlTable;
  dxl::Slave<T> slave;
  slave.init();
  int compared = 0;
  for (unsigned address = 0; address < T::kSize; ++address) {
    for (unsigned count = 1; count <= 2 && address + count <= T::kSize; ++count) {
      for (unsigned v = 0; v < 256; ++v) {
        for (uint8_t second : {uint8_t(0), uint8_t(1), uint8_t(0x80), uint8_t(0xFF)}) {
          uint8_t data[2] = {static_cast<uint8_t>(v), second};
          uint8_t by_bytes = dxl::check_byte_ranges<T>(static_cast<uint8_t>(address), data, static_cast<uint8_t>(count), 0);
          uint8_t by_map = slave.check_by_register(static_cast<uint8_t>(address), data, static_cast<uint8_t>(count));
          ASSERT_EQ(by_bytes, by_map) << "address " << address << " count " << count << " value " << v << " " << int(second);
          ++compared;
          if (count == 1) break;
        }
      }
    }
  }
  EXPECT_GT(compared, 20000);
  uint8_t a[T::kStorageSize], b[T::kStorageSize];
  for (unsigned i = 0; i < sizeof a; ++i) a[i] = static_cast<uint8_t>(i * 37 + 11);
  dxl::defaults_from_image<T>(a, 0);
  for (unsigned i = 0; i < sizeof a; ++i) slave.registers()[i] = static_cast<uint8_t>(i * 37 + 11);
  slave.factory_defaults_by_register();
  std::copy(slave.registers(), slave.registers() + sizeof b, b);
  for (unsigned i = 0; i < sizeof a; ++i) {
    if (i >= 6 && i < 16) continue;  // reserved in the EEPROM area: the image's 0, never written otherwise
    EXPECT_EQ(a[i], b[i]) << "address " << i;
  }
  EXPECT_EQ(a[vision_fw::reg::id], 200);
  EXPECT_EQ(a[vision_fw::reg::frame_counter], b[vision_fw::reg::frame_counter]) << "a measurement keeps its value";
}

}  // namespace
