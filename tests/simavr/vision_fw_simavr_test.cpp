// The real vision_fw image (build/avr/vision_fw.elf) in simavr with the
// simulated camera on its pins (host/simavr/camera_part.hpp): a region frame
// from the camera, then a grid frame on the built-in test pattern, in turn
// (vision_fw/vision.cpp). PB1 rises after a region frame and falls after a
// grid frame; PB2 is high while the firmware works and low while it waits
// for VSYNC or HREF, so its high time within a frame is the frame's cost on
// the ATmega8 @16 MHz (docs/vision_fw.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/simavr/pin_meter.hpp"
#include "host/simavr/probe.hpp"
#include "host/vision/frame_regions.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/regions.hpp"

namespace {

using mcu::host::kMs;
using vision_fw::RegionResult;

// vision_fw::State on the AVR (no padding): the Work union (the grid's 20 +
// 869 B), then algorithm, late_lines, frame_counter, result_count; the
// region results in RegionsWork after the 160-byte line and the RegionState
// fields before them (regions.hpp: runs, counts, regions, free stack).
constexpr uint16_t kAvrRegionStateResults =
    2 * vision_fw::kMaxRunsPerLine * 4 + 4 + vision_fw::kMaxRegions * 17 + vision_fw::kMaxRegions + 1;
constexpr uint16_t kAvrResultsOffset = vision_fw::kImageWidth + kAvrRegionStateResults;
constexpr uint16_t kAvrResultBytes = 9;

struct Firmware {
  mcu::host::Scheduler scheduler;
  std::string elf = host::simavr::avr_image_dir() + "/vision_fw.elf";
  host::simavr::AvrChip chip{scheduler, elf, "vision"};
  uint16_t state = 0, state_size = 0;
  Firmware() {
    auto symbols = host::simavr::data_symbols(elf);
    const char* name = "_ZN3mcu4port8InstanceIN9vision_fw5StateEE6objectE";
    if (symbols.count(name)) state = symbols.at(name);
    state_size = host::simavr::data_symbol_size(elf, "mcu::port::Instance<vision_fw::State>::object");
  }
  uint8_t byte(uint16_t offset) const { return chip.data(static_cast<uint16_t>(state + offset)); }
  uint8_t result_count() const { return byte(static_cast<uint16_t>(state_size - 1)); }
  uint8_t late_lines() const { return byte(static_cast<uint16_t>(state_size - 3)); }
  std::vector<RegionResult> results() const {
    std::vector<RegionResult> out;
    for (uint16_t i = 0; i < result_count() && i < vision_fw::kMaxResults; ++i) {
      uint16_t o = static_cast<uint16_t>(kAvrResultsOffset + i * kAvrResultBytes);
      RegionResult r;
      r.object = byte(o);
      r.pixels = static_cast<uint16_t>(byte(o + 1) | byte(o + 2) << 8);
      r.centroid_x = byte(o + 3), r.centroid_y = byte(o + 4);
      r.x_min = byte(o + 5), r.x_max = byte(o + 6), r.y_min = byte(o + 7), r.y_max = byte(o + 8);
      out.push_back(r);
    }
    return out;
  }
};

auto key(const RegionResult& r) {
  return std::make_tuple(r.object, r.pixels, r.centroid_x, r.centroid_y, r.x_min, r.x_max, r.y_min, r.y_max);
}
std::vector<RegionResult> sorted(std::vector<RegionResult> v) {
  std::sort(v.begin(), v.end(), [](const RegionResult& a, const RegionResult& b) { return key(a) < key(b); });
  return v;
}

// Runs until PB1 has risen `frames` times (region frames done), keeping each
// region frame's results as the chip had them at that edge.
struct RegionFrames {
  std::vector<std::vector<RegionResult>> results;
  std::vector<uint64_t> busy_cycles;  // PB2 high from the frame's start (the last PB1 edge) to its end
  std::vector<uint64_t> grid_cycles;  // PB2 high during the grid frames between
};

RegionFrames run_region_frames(Firmware& fw, host::simavr::CameraPart&, int frames) {
  host::simavr::PinMeter busy(fw.chip, 'B', 2);
  host::simavr::PinMeter done(fw.chip, 'B', 1);
  RegionFrames out;
  uint64_t frame_start = 0;
  done.on_edge = [&](const host::simavr::PinEdge& e) {
    if (e.level) {
      out.results.push_back(fw.results());
      out.busy_cycles.push_back(busy.high_cycles(frame_start, e.cycle));
    } else {
      out.grid_cycles.push_back(busy.high_cycles(frame_start, e.cycle));
    }
    frame_start = e.cycle;
  };
  fw.chip.power_on();
  for (int step = 0; step < 4000 && static_cast<int>(out.results.size()) < frames; ++step)
    fw.scheduler.run_until(fw.scheduler.now() + kMs);
  done.on_edge = nullptr;
  return out;
}

TEST(SimavrVision, CameraFramesGiveTheHostBuildsRegions) {
  Firmware fw;
  ASSERT_NE(fw.state, 0) << "no vision_fw::State in " << fw.elf;
  host::simavr::CameraPart camera(fw.chip);
  host::world::CameraFrame frame = host::vision::busy_field_frame(1);
  camera.set_frame(frame.stream);
  RegionFrames run = run_region_frames(fw, camera, 3);
  ASSERT_EQ(run.results.size(), 3u) << fw.chip.debug_state();
  // The host build reads the same stream through vision_fw/host/camera.cpp:
  // the AVR's timed READ Line must have sampled every byte in its slot.
  std::vector<RegionResult> host_results = host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4);
  ASSERT_GE(host_results.size(), 10u) << "the busy scene should give many regions";
  for (const auto& results : run.results) {
    ASSERT_EQ(results.size(), host_results.size());
    auto a = sorted(results), b = sorted(host_results);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(key(a[i]), key(b[i])) << "result " << i;
  }
  EXPECT_LE(fw.result_count(), vision_fw::kMaxResults);
  EXPECT_EQ(fw.late_lines(), 0) << "the default camera timing leaves every line time to be processed";
  uint64_t regions = run.busy_cycles[2], grid = run.grid_cycles[1];
  std::printf("vision_fw simavr: busy scene, %zu regions: region frame %llu busy cycles (READ Line and region "
              "growing; %.1f fps if the camera kept pace), grid frame (test pattern) %llu; static RAM %u B, stack "
              "high-water %u B, margin %d B\n",
              host_results.size(), static_cast<unsigned long long>(regions), 16e6 / regions,
              static_cast<unsigned long long>(grid), fw.chip.static_ram(), fw.chip.stack_high_water(),
              fw.chip.stack_margin());
  RecordProperty("regions_cycles_per_frame", static_cast<int>(regions));
  RecordProperty("grid_cycles_per_frame", static_cast<int>(grid));
  // READ Line alone is 120 x 320 x 9 = 345,600 cycles a frame.
  EXPECT_GT(regions, 345600u);
  EXPECT_LT(regions, 1960000u);  // the camera's frame: the firmware kept pace
  EXPECT_GT(grid, 100000u);
  EXPECT_LE(grid, 533000u);
  // RAM: the stack never reaches the static data.
  EXPECT_GE(fw.chip.stack_margin(), 40);
}

TEST(SimavrVision, LinesComingFasterThanTheyAreProcessedAreCounted) {
  Firmware fw;
  ASSERT_NE(fw.state, 0);
  // 4,000-cycle lines: READ Line takes 2,880 of them, so a line after one
  // with many runs to grow is late.
  host::simavr::CameraTiming fast;
  fast.line_cycles = 4000;
  host::simavr::CameraPart camera(fw.chip, fast);
  camera.set_frame(host::vision::busy_field_frame(2).stream);
  RegionFrames run = run_region_frames(fw, camera, 2);
  ASSERT_EQ(run.results.size(), 2u) << fw.chip.debug_state();
  EXPECT_GT(fw.late_lines(), 10);
  EXPECT_LE(fw.result_count(), vision_fw::kMaxResults);
  EXPECT_GE(fw.chip.stack_margin(), 40);
}

TEST(SimavrVision, CameraPartRejectsTimingsThatDoNotFit) {
  mcu::host::Scheduler scheduler;
  host::simavr::AvrChip chip(scheduler, host::simavr::avr_image_dir() + "/vision_fw.elf", "vision");
  host::simavr::CameraTiming t;
  t.line_cycles = 2000;  // shorter than 320 bytes of 9 cycles
  EXPECT_THROW(host::simavr::CameraPart(chip, t), std::invalid_argument);
  t = host::simavr::CameraTiming{};
  t.lines_per_frame = 100;  // fewer than the 120 active lines
  EXPECT_THROW(host::simavr::CameraPart(chip, t), std::invalid_argument);
  host::simavr::CameraPart part(chip);
  EXPECT_THROW(part.set_frame(std::vector<uint8_t>(100)), std::invalid_argument);
  // The signals as a function of the cycle: VSYNC in the first 3 lines,
  // HREF and the nibbles in the active ones.
  std::vector<uint8_t> stream(120 * 320);
  for (size_t i = 0; i < stream.size(); ++i) stream[i] = static_cast<uint8_t>(i % 16);
  part.set_frame(stream);
  EXPECT_EQ(part.port_bits(0), 0x04);                              // VSYNC
  const uint64_t line = part.timing().line_cycles;
  EXPECT_EQ(part.port_bits(3 * line), 0x00);                       // blanking
  EXPECT_EQ(part.port_bits(10 * line), 0x08);                      // HREF, byte 0 = 0
  EXPECT_EQ(part.port_bits(10 * line + 9 * 5 + 8), 0x08 | 5 << 4);  // byte 5's last cycle
  EXPECT_EQ(part.port_bits(10 * line + 9 * 6), 0x08 | 6 << 4);
  EXPECT_EQ(part.port_bits(10 * line + 9 * 320), 0x00);            // HREF low after 320 bytes
  EXPECT_EQ(part.port_bits(11 * line + 9), 0x08 | (321 % 16) << 4);  // line 1, byte 1
}

}  // namespace
