// The real vision_fw image in simavr, the camera on its pins: its EEPROM
// area kept across resets (mcu/dxl/eeprom_image.hpp, docs/vision_fw.md
// "RAM and flash"): an id, the return delay and the algorithm's settings
// written come back after a power cycle and the frames run with them; an
// image that fails its check or a byte's range (the edges image's among
// them: algorithm 2) boots with the factory defaults and answers; a write
// the range check refuses stores nothing. The edges image's own:
// vision_fw_edges_simavr_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "mcu/dxl/eeprom_image.hpp"
#include "support/packets.hpp"
#include "support/simavr_vision_on_bus.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/grid.hpp"

namespace {

using mcu::host::kMs;
namespace reg = vision_fw::reg;
using Image = dxl::EepromImage<vision_fw::ControlTable>;

class SimavrVisionEeprom : public SimavrVisionOnBus {
 protected:
  void power_cycle() {
    chip->power_off();
    chip->power_on();
    run_for(10 * kMs);
  }
  std::vector<uint8_t> area() const {
    std::vector<uint8_t> out;
    for (uint8_t a = 0; a <= Image::kSize; ++a) out.push_back(chip->eeprom(a));
    return out;
  }
  static uint8_t check_of(const std::vector<uint8_t>& image) { return Image::check_of(image.data()); }
  // Until the stored image holds `value` at `address` and its check: the
  // main loop saves between frames.
  bool saved(uint8_t address, uint8_t value) {
    for (int i = 0; i < 200; ++i) {
      std::vector<uint8_t> image = area();
      if (image[address] == value && image[Image::kSize] == check_of(image)) return true;
      run_for(10 * kMs);
    }
    return false;
  }
  uint8_t frames_moved(uint8_t id) {
    uint8_t start = 0, now = 0;
    EXPECT_EQ(master.read(id, reg::frame_counter, 1, &start), dxl::Result::kOk);
    for (int i = 0; i < 100 && now == start; ++i) {
      run_for(5 * kMs);
      EXPECT_EQ(master.read(id, reg::frame_counter, 1, &now), dxl::Result::kOk);
    }
    return static_cast<uint8_t>(now - start);
  }
};

TEST_F(SimavrVisionEeprom, WrittenSettingsSurviveAResetAndTheFramesRunWithThem) {
  const uint8_t settings[] = {vision_fw::kGrid, 9, 5};  // algorithm, min_pixels, grid_threshold
  ASSERT_EQ(master.write(kId, reg::algorithm, settings, 3), dxl::Result::kOk);
  ASSERT_EQ(master.write_byte(kId, reg::return_delay_time, 0), dxl::Result::kOk);
  ASSERT_EQ(master.write_byte(kId, reg::id, 201), dxl::Result::kOk);
  ASSERT_TRUE(saved(reg::id, 201));
  const std::vector<uint8_t> image = area();
  EXPECT_EQ(image[reg::algorithm], vision_fw::kGrid);
  EXPECT_EQ(image[reg::min_pixels], 9);
  EXPECT_EQ(image[reg::return_delay_time], 0);
  power_cycle();
  master.retries = 2;
  EXPECT_NE(master.ping(kId), dxl::Result::kOk) << "the factory id";
  master.retries = 80;
  ASSERT_EQ(master.ping(201), dxl::Result::kOk);
  uint8_t got[3] = {};
  ASSERT_EQ(master.read(201, reg::algorithm, 3, got), dxl::Result::kOk);
  EXPECT_EQ(got[0], vision_fw::kGrid);
  EXPECT_EQ(got[1], 9);
  EXPECT_EQ(got[2], 5);
  ASSERT_EQ(master.read(201, reg::return_delay_time, 1, got), dxl::Result::kOk);
  EXPECT_EQ(got[0], 0);
  uint16_t model = 0;
  ASSERT_EQ(master.read_word(201, reg::model_number, model), dxl::Result::kOk);
  EXPECT_EQ(model, vision_fw::kModelNumber);
  // The grid runs from the reset on: a frame's result_count is a half's rows.
  EXPECT_GE(frames_moved(201), 1);
  ASSERT_EQ(master.read(201, reg::result_count, 1, got), dxl::Result::kOk);
  EXPECT_TRUE(got[0] == vision_fw::kGridHalfRows || got[0] == vision_fw::kGridRows || got[0] == vision_fw::kGrowing)
      << int(got[0]);
  std::printf("the EEPROM area saved (%u B and its check) and back after a reset; stack margin %d B\n",
              unsigned(Image::kSize), chip->stack_margin());
}

TEST_F(SimavrVisionEeprom, ACorruptImageBootsWithTheFactoryDefaultsAndAnswers) {
  ASSERT_EQ(master.write_byte(kId, reg::min_pixels, 9), dxl::Result::kOk);
  ASSERT_TRUE(saved(reg::min_pixels, 9));
  std::vector<uint8_t> eeprom(512);
  for (uint16_t a = 0; a < 512; ++a) eeprom[a] = chip->eeprom(a);
  std::vector<std::vector<uint8_t>> corrupt(4, eeprom);
  corrupt[0][reg::min_pixels] ^= 0x01;   // a byte: the check fails
  corrupt[1][Image::kSize] ^= 0x80;      // the check byte
  corrupt[2][reg::id] = 254;             // the check holds, the range does not
  corrupt[2][Image::kSize] = check_of(corrupt[2]);
  corrupt[3][reg::algorithm] = vision_fw::kEdges;  // vision_fw_edges' image: algorithm 2, threshold 6
  corrupt[3][reg::grid_threshold] = vision_fw::EdgesImage::kThreshold;
  corrupt[3][Image::kSize] = check_of(corrupt[3]);
  for (size_t i = 0; i < corrupt.size(); ++i) {
    chip->power_off();
    ASSERT_TRUE(chip->load_eeprom(corrupt[i]));
    chip->power_on();
    run_for(10 * kMs);
    EXPECT_EQ(master.ping(kId), dxl::Result::kOk) << "case " << i;
    EXPECT_EQ(read_byte(reg::min_pixels), 4) << "case " << i;
    EXPECT_EQ(read_byte(reg::return_delay_time), 250) << "case " << i;
    EXPECT_GE(frames_moved(kId), 1) << "case " << i << ": frames run";
  }
}

TEST_F(SimavrVisionEeprom, AWriteTheRangeCheckRefusesStoresNothing) {
  const std::vector<uint8_t> before = area();
  for (const test::Bytes& w : {test::Bytes{reg::algorithm, vision_fw::kEdges}, test::Bytes{reg::grid_threshold, 16},
                               test::Bytes{reg::id, 254}, test::Bytes{reg::firmware_version, 2},
                               test::Bytes{reg::min_pixels, 9, 0}}) {
    ASSERT_EQ(master.write(kId, w[0], &w[1], static_cast<uint8_t>(w.size() - 1)), dxl::Result::kOk);
    EXPECT_EQ(master.last_error(), dxl::kRangeError) << "address " << int(w[0]);
  }
  run_for(500 * kMs);  // some frames' main loops
  EXPECT_EQ(area(), before) << "nothing stored";
  EXPECT_EQ(read_byte(reg::min_pixels), 4);
}

}  // namespace
