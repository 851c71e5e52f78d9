// The real vision_fw image (build/avr/vision_fw.elf) in simavr on the
// virtual bus, the simulated camera on its pins: PING, READ and WRITE of its
// control table, the region list of a rendered frame through the window,
// equal to the host build's, and packets cut by the camera lines' reads
// (interrupts off) dropped, never executed (docs/vision_fw.md: the bus and
// the camera).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <tuple>
#include <vector>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/vision/bus_grid.hpp"
#include "host/vision/bus_regions.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/simavr_frames.hpp"
#include "support/region_keys.hpp"
#include "support/simavr_vision_on_bus.hpp"
#include "support/packets.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/grid.hpp"

namespace {

using mcu::host::kMs;
namespace reg = vision_fw::reg;

using region_keys::key;
using region_keys::sorted;

class SimavrVisionBus : public SimavrVisionOnBus {
 protected:

};

TEST_F(SimavrVisionBus, AnswersPingAndItsModelNumber) {
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
  uint16_t model = 0;
  ASSERT_EQ(master.read_word(kId, reg::model_number, model), dxl::Result::kOk);
  EXPECT_EQ(model, vision_fw::kModelNumber);
  EXPECT_EQ(read_byte(reg::firmware_version), vision_fw::kFirmwareVersion);
  EXPECT_EQ(read_byte(reg::id), kId);
  master.retries = 2;
  EXPECT_EQ(master.ping(kId + 1), dxl::Result::kTimeout);  // nobody else
}

TEST_F(SimavrVisionBus, WritesItsSettingsAndRefusesWhatItCannotRun) {
  ASSERT_EQ(master.write_byte(kId, reg::min_pixels, 10), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), 0);
  EXPECT_EQ(read_byte(reg::min_pixels), 10);
  // Edge clustering is not in this image; result_index past the grid's 24 rows.
  ASSERT_EQ(master.write_byte(kId, reg::algorithm, vision_fw::kEdges), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), dxl::kRangeError);
  ASSERT_EQ(master.write_byte(kId, reg::result_index, 24), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), dxl::kRangeError);
  ASSERT_EQ(master.write_byte(kId, reg::frame_counter, 0), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), dxl::kRangeError);
  EXPECT_EQ(read_byte(reg::algorithm), vision_fw::kRegions);
  EXPECT_EQ(read_byte(reg::result_index), 0);
}

TEST_F(SimavrVisionBus, ReadsTheRegionsOfTheCamerasFrameAsTheHostBuildFindsThem) {
  auto expected = sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4));
  ASSERT_GE(expected.size(), 10u);
  // As a master does (docs/vision_fw.md): a short read every few
  // milliseconds until a frame ends, then the list at once, in the
  // vertical blanking that follows.
  uint8_t start = read_byte(reg::frame_counter);
  host::vision::BusRegions got;
  int attempts = 0;
  for (; attempts < 5; ++attempts) {
    uint8_t frame_now = start;
    while (frame_now == start) {
      run_for(5 * kMs);
      frame_now = read_byte(reg::frame_counter);
    }
    got = host::vision::read_bus_regions(master, kId);
    ASSERT_EQ(got.result, dxl::Result::kOk);
    if (!got.torn) break;
    start = frame_now;
  }
  ASSERT_FALSE(got.torn) << "no read in a blanking interval";
  auto regions = sorted(got.regions);
  ASSERT_EQ(regions.size(), expected.size());
  for (size_t i = 0; i < regions.size(); ++i) EXPECT_EQ(key(regions[i]), key(expected[i])) << "region " << i;
  EXPECT_EQ(read_byte(reg::late_lines), 0) << "the bus's interrupts between lines cost no camera line";
  std::printf("vision_fw on the bus in simavr: %zu regions of frame %u read (%d tries); static RAM %u B, stack high-water %u B, "
              "margin %d B; %llu bytes lost to line reads\n",
              regions.size(), got.frame, attempts + 1, chip->static_ram(), chip->stack_high_water(), chip->stack_margin(),
              static_cast<unsigned long long>(chip->overruns()));
  EXPECT_GE(chip->stack_margin(), 16) << "the stack, the bus's interrupt on top of a line's growing, stays clear";
}

TEST_F(SimavrVisionBus, TheGridReadOverTheBusEqualsTheHostBuildsThenRegionsAgain) {
  const auto expected = host::vision::stream_grid(frame.stream, vision_fw::kDefaultLut, 3);
  ASSERT_EQ(read_byte(reg::grid_threshold), 3);
  ASSERT_EQ(master.write_byte(kId, reg::algorithm, vision_fw::kGrid), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), 0);
  // Both halves, each read in the time its frame leaves it (docs/vision_fw.md):
  // rows 12-23 in the blanking after their frame, 24 transactions and two
  // reads of the counters, at return delay 0.
  ASSERT_EQ(master.write_byte(kId, reg::return_delay_time, 0), dxl::Result::kOk);
  std::vector<uint8_t> cells(expected.size(), 0xEE);
  bool have[2] = {false, false};
  int halves = 0;
  for (int attempts = 0; attempts < 12 && !(have[0] && have[1]); ++attempts) {
    uint8_t start = read_byte(reg::frame_counter);
    while (read_byte(reg::frame_counter) == start) run_for(2 * kMs);
    host::vision::BusGridHalf half = host::vision::read_bus_grid_half(master, kId);
    ASSERT_EQ(half.result, dxl::Result::kOk);
    if (half.torn) continue;
    ++halves;
    ASSERT_TRUE(half.first_row == 0 || half.first_row == vision_fw::kGridHalfRows);
    std::copy(half.cells.begin(), half.cells.end(), cells.begin() + half.first_row * vision_fw::kGridColumns);
    have[half.first_row != 0] = true;
  }
  ASSERT_TRUE(have[0] && have[1]) << "both halves read in " << halves << " halves";
  for (int r = 0; r < vision_fw::kGridRows; ++r)
    for (int c = 0; c < vision_fw::kGridColumns; ++c)
      EXPECT_EQ(int(cells[r * 32 + c]), int(expected[r * 32 + c])) << "row " << r << " column " << c;
  EXPECT_NE(std::count(cells.begin(), cells.end(), 0x44), 0) << "field cells";
  EXPECT_EQ(read_byte(reg::late_lines), 0);
  std::printf("vision_fw grid on the bus in simavr: 24 rows read (%d halves); static RAM %u B, stack high-water %u B, "
              "margin %d B\n",
              halves, chip->static_ram(), chip->stack_high_water(), chip->stack_margin());
  EXPECT_GE(chip->stack_margin(), 16);

  // Back to region growing: the next whole frame's regions are the host build's.
  ASSERT_EQ(master.write_byte(kId, reg::algorithm, vision_fw::kRegions), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), 0);
  auto want = sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4));
  host::vision::BusRegions got;
  for (int attempts = 0; attempts < 6; ++attempts) {
    uint8_t start = read_byte(reg::frame_counter);
    while (read_byte(reg::frame_counter) == start) run_for(5 * kMs);
    got = host::vision::read_bus_regions(master, kId);
    ASSERT_EQ(got.result, dxl::Result::kOk);
    if (!got.torn) break;
  }
  ASSERT_FALSE(got.torn);
  auto regions = sorted(got.regions);
  ASSERT_EQ(regions.size(), want.size());
  for (size_t i = 0; i < regions.size(); ++i) EXPECT_EQ(key(regions[i]), key(want[i])) << "region " << i;
}

TEST_F(SimavrVisionBus, ARefusedAlgorithmChangesNothing) {
  ASSERT_EQ(master.write_byte(kId, reg::algorithm, vision_fw::kGrid), dxl::Result::kOk);
  ASSERT_EQ(master.last_error(), 0);
  for (uint8_t bad : {uint8_t(vision_fw::kEdges), uint8_t(3), uint8_t(255)}) {
    ASSERT_EQ(master.write_byte(kId, reg::algorithm, bad), dxl::Result::kOk);
    EXPECT_EQ(master.last_error(), dxl::kRangeError) << int(bad);
  }
  EXPECT_EQ(read_byte(reg::algorithm), vision_fw::kGrid);
  run_for(300 * kMs);  // frames go on as grid frames: result_count 12 or 24 between them
  uint8_t start = read_byte(reg::frame_counter);
  while (read_byte(reg::frame_counter) == start) run_for(5 * kMs);
  uint8_t count = read_byte(reg::result_count);
  EXPECT_TRUE(count == vision_fw::kGridHalfRows || count == vision_fw::kGridRows || count == vision_fw::kGrowing)
      << int(count);
  EXPECT_EQ(read_byte(reg::algorithm), vision_fw::kGrid);
}

TEST_F(SimavrVisionBus, GridFramesUnderAnsweredTrafficKeepTheStackClear) {
  // As AnsweredWritesAndReadsThroughFramesKeepTheStackClear, with the grid
  // running: WRITEs answered at return delay 0 and row READs back to back
  // for four frames (two grids).
  ASSERT_EQ(master.write_byte(kId, reg::algorithm, vision_fw::kGrid), dxl::Result::kOk);
  ASSERT_EQ(master.write_byte(kId, reg::return_delay_time, 0), dxl::Result::kOk);
  const mcu::host::Time end = scheduler.now() + 500 * kMs;
  int answered = 0;
  uint8_t window[vision_fw::kWindowSize];
  uint8_t row = 0;
  while (scheduler.now() < end) {
    answered += master.write_byte(kId, reg::result_index, row) == dxl::Result::kOk;
    answered += master.read(kId, reg::results, sizeof window, window) == dxl::Result::kOk;
    row = static_cast<uint8_t>((row + 1) % vision_fw::kGridRows);
  }
  EXPECT_GT(answered, 100);
  std::printf("grid under answered traffic: %d transactions; stack high-water %u B, margin %d B\n", answered,
              chip->stack_high_water(), chip->stack_margin());
  EXPECT_GE(chip->stack_margin(), 8);
  EXPECT_EQ(read_byte(reg::algorithm), vision_fw::kGrid);
}

TEST_F(SimavrVisionBus, PacketsCutByLineReadsAreDroppedNeverExecuted) {
  // Bad and good WRITEs of min_pixels back to back for two frames: the
  // packets cut by line reads are dropped whole, so min_pixels only ever
  // takes 7, and the module answers afterwards.
  flood_with_cut_writes(250 * kMs);
  EXPECT_GT(chip->overruns(), 10u) << "the flood should have met line reads";
  run_for(5 * kMs);
  EXPECT_EQ(read_byte(reg::min_pixels), 7);
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
  std::printf("flood: %llu bytes lost to line reads; stack high-water %u B, margin %d B\n",
              static_cast<unsigned long long>(chip->overruns()), chip->stack_high_water(), chip->stack_margin());
  EXPECT_GE(chip->stack_margin(), 16);
}

TEST_F(SimavrVisionBus, AnsweredWritesAndReadsThroughFramesKeepTheStackClear) {
  // The deepest the interrupts go: a WRITE answered at once (return delay
  // 0), its status leaving while the write path runs, on top of a line's
  // growing; and window READs. For two frames, back to back.
  ASSERT_EQ(master.write_byte(kId, reg::return_delay_time, 0), dxl::Result::kOk);
  const mcu::host::Time end = scheduler.now() + 250 * kMs;
  int answered = 0;
  uint8_t window[vision_fw::kWindowSize];
  while (scheduler.now() < end) {
    answered += master.write_byte(kId, reg::min_pixels, 4) == dxl::Result::kOk;
    answered += master.read(kId, reg::results, sizeof window, window) == dxl::Result::kOk;
  }
  EXPECT_GT(answered, 100);
  std::printf("answered traffic: %d transactions; stack high-water %u B, margin %d B\n", answered,
              chip->stack_high_water(), chip->stack_margin());
  EXPECT_GE(chip->stack_margin(), 8);
  EXPECT_EQ(read_byte(reg::min_pixels), 4);
}

TEST_F(SimavrVisionBus, ThePacketsInterByteTimeoutRunsOnTheSlowerTick) {
  // The image's tick is 250 Hz (mcu/hal/clock.hpp: MCU_TICK_HZ), the
  // parser's 100 ms timeout 25 ticks. A WRITE sent two bytes at a time (two
  // bytes fit the USART through a line read: none is lost), its last two 60
  // ms after the rest, is taken; one whose last two come 120 ms late is
  // dropped by the timeout, and the module answers afterwards.
  auto send_in_pairs = [&](const test::Bytes& packet, mcu::host::Time last_gap) {
    for (size_t i = 0; i < packet.size(); i += 2) {
      run_for(i + 2 >= packet.size() ? last_gap : 2 * kMs);
      master_port.send(packet.data() + i, static_cast<uint8_t>(std::min<size_t>(2, packet.size() - i)));
    }
    run_for(5 * kMs);
    master_port.discard_input();
  };
  send_in_pairs(test::instruction(kId, dxl::kWrite, {reg::min_pixels, 9}), 60 * kMs);
  EXPECT_EQ(read_byte(reg::min_pixels), 9) << "a 60 ms pause is within the timeout";
  send_in_pairs(test::instruction(kId, dxl::kWrite, {reg::min_pixels, 5}), 120 * kMs);
  EXPECT_EQ(read_byte(reg::min_pixels), 9) << "a 120 ms pause should drop the packet";
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
}

}  // namespace
