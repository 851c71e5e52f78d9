// vision_fw's EEPROM area kept across resets (mcu/dxl/eeprom_image.hpp,
// docs/vision_fw.md "RAM and flash"), the host build on the virtual bus:
// the id, baud rate, return delay and the algorithm's settings written,
// then a power cycle brings them back; an image that fails its check or a
// byte's range boots with the factory defaults and answers; a write the
// range check refuses stores nothing; RESET stores the defaults.
#include <gtest/gtest.h>

#include <vector>

#include "mcu/dxl/eeprom_image.hpp"
#include "mcu/host/mcu.hpp"
#include "support/packets.hpp"
#include "support/vision_module_on_bus.hpp"
#include "vision_fw/control_table.hpp"

namespace test {
namespace {

using mcu::host::kMs;
namespace reg = vision_fw::reg;
using Image = dxl::EepromImage<vision_fw::ControlTable>;

class VisionEeprom : public VisionModuleOnBus {
 protected:
  void power_cycle() {
    module->power_off();
    module->power_on();
    run_for(5 * kMs);
  }
  std::vector<uint8_t> eeprom() const {
    std::vector<uint8_t> out;
    for (uint16_t a = 0; a < 512; ++a) out.push_back(module->eeprom(a));
    return out;
  }
  // The image of the area as a save leaves it: regs' bytes, then the check.
  static std::vector<uint8_t> image_of(const std::vector<uint8_t>& area) {
    std::vector<uint8_t> out = area;
    out.push_back(Image::check_of(area.data()));
    return out;
  }
  void write_ok(uint8_t id, uint8_t address, const Bytes& data) {
    EXPECT_EQ(master.write(id, address, data.data(), static_cast<uint8_t>(data.size())), dxl::Result::kOk)
        << "address " << int(address);
  }
};

TEST_F(VisionEeprom, WrittenSettingsSurviveAPowerCycle) {
  write_ok(kId, reg::algorithm, {vision_fw::kGrid, 9, 5});  // algorithm, min_pixels, grid_threshold
  write_ok(kId, reg::return_delay_time, {0});
  write_ok(kId, reg::id, {201});
  // Status return level 1 (answered with the level it found): from then on
  // PING and READ answered, WRITEs not.
  EXPECT_EQ(exchange(instruction(201, dxl::kWrite, {reg::status_return_level, 1})), status(201, 0));
  run_for(250 * kMs);  // a byte a poll as the EEPROM is ready, 8.5 ms each: from an erased one, all 21
  // The stored image is the area's bytes and its check.
  std::vector<uint8_t> area;
  for (uint8_t a = 0; a < Image::kSize; ++a) area.push_back(module->eeprom(a));
  EXPECT_EQ(module->eeprom(Image::kSize), image_of(area).back());
  EXPECT_EQ(area[reg::id], 201);
  EXPECT_EQ(area[reg::min_pixels], 9);
  power_cycle();
  EXPECT_NE(master.ping(kId), dxl::Result::kOk) << "the old id";
  ASSERT_EQ(master.ping(201), dxl::Result::kOk);
  uint8_t got[3] = {};
  ASSERT_EQ(master.read(201, reg::algorithm, 3, got), dxl::Result::kOk);
  EXPECT_EQ(got[0], vision_fw::kGrid);
  EXPECT_EQ(got[1], 9);
  EXPECT_EQ(got[2], 5);
  ASSERT_EQ(master.read(201, reg::return_delay_time, 1, got), dxl::Result::kOk);
  EXPECT_EQ(got[0], 0);
  ASSERT_EQ(master.read(201, reg::status_return_level, 1, got), dxl::Result::kOk);
  EXPECT_EQ(got[0], 1);
  uint8_t model[3] = {};
  ASSERT_EQ(master.read(201, reg::model_number, 3, model), dxl::Result::kOk);
  EXPECT_EQ(model[0] | model[1] << 8, vision_fw::kModelNumber) << "read-only bytes are the firmware's";
  EXPECT_EQ(model[2], vision_fw::kFirmwareVersion);
  // The baud rate too: at 500 kbps (3) after the next reset.
  EXPECT_TRUE(exchange(instruction(201, dxl::kWrite, {reg::baud_rate, 3})).empty());
  master_port.set_baud(3);
  run_for(100 * kMs);
  power_cycle();
  EXPECT_EQ(master.ping(201), dxl::Result::kOk) << "at 500 kbps";
  master_port.set_baud(1);
  EXPECT_NE(master.ping(201), dxl::Result::kOk) << "not at 1 Mbps";
}

TEST_F(VisionEeprom, ACorruptImageBootsWithTheFactoryDefaultsAndAnswers) {
  write_ok(kId, reg::min_pixels, {9});
  write_ok(kId, reg::id, {201});
  run_for(250 * kMs);
  const std::vector<uint8_t> saved = eeprom();
  // A byte of the area hit (its check no longer holds), the check byte
  // hit, and an image whose check holds with a value out of its range.
  std::vector<std::vector<uint8_t>> corrupt(3, saved);
  corrupt[0][reg::min_pixels] ^= 0x10;
  corrupt[1][Image::kSize] ^= 0x01;
  std::vector<uint8_t> area(saved.begin(), saved.begin() + Image::kSize);
  area[reg::grid_threshold] = 0;  // its range is 1..15
  std::vector<uint8_t> bad_range = image_of(area);
  std::copy(bad_range.begin(), bad_range.end(), corrupt[2].begin());
  for (size_t i = 0; i < corrupt.size(); ++i) {
    module->power_off();
    ASSERT_TRUE(module->load_eeprom(corrupt[i]));
    module->power_on();
    run_for(5 * kMs);
    EXPECT_EQ(master.ping(kId), dxl::Result::kOk) << "case " << i << ": the factory id";
    EXPECT_NE(master.ping(201), dxl::Result::kOk) << "case " << i;
    EXPECT_EQ(read_byte(reg::min_pixels), 4) << "case " << i;
    EXPECT_EQ(read_byte(reg::grid_threshold), 3) << "case " << i;
    EXPECT_EQ(read_byte(reg::return_delay_time), 250) << "case " << i;
  }
  // An erased EEPROM (a new chip): the defaults.
  module->power_off();
  ASSERT_TRUE(module->load_eeprom(std::vector<uint8_t>(512, 0xFF)));
  module->power_on();
  run_for(5 * kMs);
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
  EXPECT_EQ(read_byte(reg::min_pixels), 4);
}

TEST_F(VisionEeprom, AWriteTheRangeCheckRefusesStoresNothing) {
  const std::vector<uint8_t> before = eeprom();
  for (const Bytes& w : {Bytes{reg::algorithm, vision_fw::kEdges}, Bytes{reg::grid_threshold, 0},
                         Bytes{reg::id, 254}, Bytes{reg::status_return_level, 3}, Bytes{reg::model_number, 1},
                         Bytes{reg::min_pixels, 9, 16}}) {  // the last: min_pixels taken, grid_threshold not: none
    EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, w)), status(kId, dxl::kRangeError)) << "address " << int(w[0]);
  }
  run_for(100 * kMs);
  EXPECT_EQ(eeprom(), before) << "nothing stored";
  // RAM registers are not stored either.
  write_ok(kId, reg::result_index, {3});
  run_for(100 * kMs);
  EXPECT_EQ(eeprom(), before);
  power_cycle();
  EXPECT_EQ(read_byte(reg::min_pixels), 4);
  EXPECT_EQ(read_byte(reg::result_index), 0);
}

TEST_F(VisionEeprom, ResetStoresTheFactoryDefaults) {
  write_ok(kId, reg::min_pixels, {9});
  run_for(250 * kMs);
  power_cycle();
  ASSERT_EQ(read_byte(reg::min_pixels), 9);
  ASSERT_EQ(exchange(instruction(kId, dxl::kReset)), status(kId, 0));
  run_for(50 * kMs);  // min_pixels and the check byte
  power_cycle();
  EXPECT_EQ(read_byte(reg::min_pixels), 4);
}

}  // namespace
}  // namespace test
