// vision_fw on a host Mcu on the virtual bus with a master, its camera a
// rendered view (host/vision/frame_feed.hpp): Protocol 1.0 answers byte for
// byte, its settings written and refused by range, the region list of the
// frame through the results window, and corrupt or cut packets that change
// nothing. The host build's frames take no simulated time; the feed paces
// them at the simulated camera's rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <tuple>
#include <vector>

#include "host/vision/bus_grid.hpp"
#include "host/vision/bus_regions.hpp"
#include "host/vision/frame_feed.hpp"
#include "host/vision/frame_regions.hpp"
#include "mcu/host/mcu.hpp"
#include "support/region_keys.hpp"
#include "support/vision_module_on_bus.hpp"
#include "support/packets.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/grid.hpp"

namespace test {
namespace {

using mcu::host::kMs;
namespace reg = vision_fw::reg;

using region_keys::key;
using region_keys::sorted;

class VisionModule : public VisionModuleOnBus {
 protected:
  void expect_regions(uint16_t min_pixels) {
    auto expected = sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, min_pixels));
    host::vision::BusRegions got = host::vision::read_bus_regions(master, kId);
    ASSERT_EQ(got.result, dxl::Result::kOk);
    EXPECT_FALSE(got.torn);
    auto regions = sorted(got.regions);
    ASSERT_EQ(regions.size(), expected.size()) << "min_pixels " << min_pixels;
    for (size_t i = 0; i < regions.size(); ++i) EXPECT_EQ(key(regions[i]), key(expected[i])) << "region " << i;
  }
};

TEST_F(VisionModule, AnswersPingAndReadsItsModelNumberByteForByte) {
  // FF FF C8 02 01 CHK = ~(0xC8 + 2 + 1) = 0x34.
  EXPECT_EQ(exchange({0xFF, 0xFF, 0xC8, 0x02, 0x01, 0x34}), Bytes({0xFF, 0xFF, 0xC8, 0x02, 0x00, 0x35}));
  // Model 0x5102 low byte first, then the version.
  EXPECT_EQ(exchange(instruction(kId, dxl::kRead, {0, 3})), status(kId, 0, {0x02, 0x51, vision_fw::kFirmwareVersion}));
  EXPECT_EQ(exchange(instruction(kId + 1, dxl::kPing)), Bytes());
  EXPECT_EQ(exchange(instruction(dxl::kBroadcastId, dxl::kPing)), Bytes());  // broadcast: never answered
}

TEST_F(VisionModule, WritesItsSettingsAndRefusesWhatItCannotRun) {
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::min_pixels, 10, 5})), status(kId, 0));
  EXPECT_EQ(read_byte(reg::min_pixels), 10);
  EXPECT_EQ(read_byte(reg::grid_threshold), 5);
  // Region growing and the grid in this image, not edges; thresholds and
  // indices by range; the figures are read-only; past the window is past
  // the table.
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::algorithm, vision_fw::kEdges})), status(kId, dxl::kRangeError));
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::grid_threshold, 0})), status(kId, dxl::kRangeError));
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::result_index, 24})), status(kId, dxl::kRangeError));
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::frame_counter, 0})), status(kId, dxl::kRangeError));
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::results, 0})), status(kId, dxl::kRangeError));
  EXPECT_EQ(exchange(instruction(kId, dxl::kRead, {reg::results, vision_fw::kWindowSize + 1})), status(kId, dxl::kRangeError));
  EXPECT_EQ(read_byte(reg::algorithm), vision_fw::kRegions);
  EXPECT_EQ(read_byte(reg::grid_threshold), 5);
  EXPECT_EQ(read_byte(reg::result_index), 0);
  // Longer than the module's 8-parameter receive buffer: refused whole.
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::algorithm, 0, 20, 3, 0, 0, 0, 0, 0})), status(kId, dxl::kRangeError));
  EXPECT_EQ(read_byte(reg::min_pixels), 10);
}

TEST_F(VisionModule, ReadsTheRegionsOfARenderedFrameThroughTheWindow) {
  EXPECT_GT(read_byte(reg::frame_counter), 0);
  ASSERT_GE(read_byte(reg::result_count), 10);
  expect_regions(4);
  // A new threshold from the next frame on.
  ASSERT_EQ(master.write_byte(kId, reg::min_pixels, 60), dxl::Result::kOk);
  uint8_t frame_before = read_byte(reg::frame_counter);
  while (read_byte(reg::frame_counter) == frame_before) run_for(10 * kMs);
  expect_regions(60);
  // The window past the last region reads zeros.
  uint8_t count = read_byte(reg::result_count);
  ASSERT_LT(count, vision_fw::kMaxResults);
  ASSERT_EQ(master.write_byte(kId, reg::result_index, count), dxl::Result::kOk);
  uint8_t window[vision_fw::kWindowSize];
  ASSERT_EQ(master.read(kId, reg::results, sizeof window, window), dxl::Result::kOk);
  EXPECT_EQ(std::count(window, window + sizeof window, 0), static_cast<long>(sizeof window));
  // Reads that start inside the window or cross into it: the same bytes.
  ASSERT_EQ(master.write_byte(kId, reg::result_index, 0), dxl::Result::kOk);
  uint8_t whole[vision_fw::kWindowSize], part[10], across[12];
  ASSERT_EQ(master.read(kId, reg::results, sizeof whole, whole), dxl::Result::kOk);
  ASSERT_EQ(master.read(kId, reg::results + 11, sizeof part, part), dxl::Result::kOk);
  EXPECT_TRUE(std::equal(part, part + sizeof part, whole + 11));
  ASSERT_EQ(master.read(kId, reg::results - 4, sizeof across, across), dxl::Result::kOk);
  EXPECT_EQ(across[3], read_byte(static_cast<uint8_t>(reg::results - 1)));
  EXPECT_TRUE(std::equal(across + 4, across + sizeof across, whole));
}

TEST_F(VisionModule, GridsTheFrameInTwoHalvesReadThroughTheWindow) {
  // algorithm 1: rows 0-11 in one frame, 12-23 in the next, each half
  // through the window (host/vision/bus_grid), together the host's grid of
  // the same stream; a row outside the half held reads zeros; algorithm 0
  // gives the regions again from the next frame.
  const auto expected = host::vision::stream_grid(frame.stream, vision_fw::kDefaultLut, 3);
  ASSERT_EQ(master.write_byte(kId, reg::algorithm, vision_fw::kGrid), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), 0);
  std::vector<uint8_t> cells(expected.size(), 0xEE);
  bool have[2] = {false, false};
  for (int tries = 0; tries < 8 && !(have[0] && have[1]); ++tries) {
    uint8_t before = read_byte(reg::frame_counter);
    while (read_byte(reg::frame_counter) == before) run_for(10 * kMs);
    host::vision::BusGridHalf half = host::vision::read_bus_grid_half(master, kId);
    ASSERT_EQ(half.result, dxl::Result::kOk);
    if (half.torn) continue;
    std::copy(half.cells.begin(), half.cells.end(), cells.begin() + half.first_row * vision_fw::kGridColumns);
    have[half.first_row != 0] = true;
    // The other half's rows read zeros.
    uint8_t other = half.first_row ? 0 : vision_fw::kGridHalfRows;
    ASSERT_EQ(master.write_byte(kId, reg::result_index, other), dxl::Result::kOk);
    uint8_t window[vision_fw::kWindowSize];
    ASSERT_EQ(master.read(kId, reg::results, sizeof window, window), dxl::Result::kOk);
    EXPECT_EQ(std::count(window, window + sizeof window, 0), static_cast<long>(sizeof window)) << "row " << int(other);
  }
  ASSERT_TRUE(have[0] && have[1]);
  EXPECT_EQ(cells, expected);
  ASSERT_EQ(master.write_byte(kId, reg::algorithm, vision_fw::kRegions), dxl::Result::kOk);
  uint8_t before = read_byte(reg::frame_counter);
  while (read_byte(reg::frame_counter) == before) run_for(10 * kMs);
  expect_regions(4);
}

TEST_F(VisionModule, CorruptOrCutPacketsChangeNothing) {
  Bytes write = instruction(kId, dxl::kWrite, {reg::min_pixels, 99});
  Bytes corrupt = write;
  corrupt[6] = 98;  // the data byte, the checksum left as it was
  EXPECT_EQ(exchange(corrupt), status(kId, dxl::kChecksumError));
  // Cut after the address: the rest never comes; the parser drops it after
  // 100 ms, and the next packet is read from its own header.
  EXPECT_EQ(exchange(Bytes(write.begin(), write.begin() + 6), 150 * kMs), Bytes());
  EXPECT_EQ(exchange(instruction(kId, dxl::kPing)), status(kId, 0));
  // A byte lost in the middle: the next packet's bytes fill the gap and the
  // checksum fails.
  Bytes lost = write;
  lost.erase(lost.begin() + 5);
  Bytes both = lost;
  Bytes ping = instruction(kId, dxl::kPing);
  both.insert(both.end(), ping.begin(), ping.end());
  exchange(both);
  EXPECT_EQ(read_byte(reg::min_pixels), 4);
  EXPECT_EQ(exchange(write), status(kId, 0));
  EXPECT_EQ(read_byte(reg::min_pixels), 99);
}

}  // namespace
}  // namespace test
