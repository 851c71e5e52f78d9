// The real vision_fw image (build/avr/vision_fw.elf) in simavr with the
// simulated camera on its pins (host/simavr/camera_part.hpp): region frames
// from the camera (vision_fw/vision.cpp; its bus: vision_fw_bus_simavr_test).
// PB1 rises after a region frame; PB2 is high while the firmware works and
// low while it waits for VSYNC or HREF, so its high time within a frame is
// the frame's cost on the ATmega8 @16 MHz (docs/vision_fw.md). The grid's
// frame runs in tests/avr/vision_grid_bench (regions and grid in turn, PB1
// falling after a grid frame).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/simavr_frames.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/regions.hpp"

namespace {

using vision_fw::RegionResult;

auto key(const RegionResult& r) {
  return std::make_tuple(r.object, r.pixels, r.centroid_x, r.centroid_y, r.x_min, r.x_max, r.y_min, r.y_max);
}
std::vector<RegionResult> sorted(std::vector<RegionResult> v) {
  std::sort(v.begin(), v.end(), [](const RegionResult& a, const RegionResult& b) { return key(a) < key(b); });
  return v;
}

TEST(SimavrVision, CameraFramesGiveTheHostBuildsRegions) {
  host::world::CameraFrame frame = host::vision::busy_field_frame(1);
  host::vision::SimavrVisionRun run = host::vision::run_vision_simavr(host::vision::vision_fw_elf(), frame.stream, 3);
  ASSERT_EQ(run.frames.size(), 3u);
  // The host build reads the same stream through vision_fw/host/camera.cpp:
  // the AVR's timed READ Line must have sampled every byte in its slot.
  std::vector<RegionResult> host_results = host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4);
  ASSERT_GE(host_results.size(), 10u) << "the busy scene should give many regions";
  for (const auto& f : run.frames) {
    ASSERT_EQ(f.results.size(), host_results.size());
    auto a = sorted(f.results), b = sorted(host_results);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(key(a[i]), key(b[i])) << "result " << i;
  }
  EXPECT_EQ(run.late_lines, 0) << "the default camera timing leaves every line time to be processed";
  const host::vision::SimavrRegionFrame& f = run.frames[2];
  std::printf("vision_fw simavr: busy scene, %zu regions: region frame %llu busy cycles (READ Line and region "
              "growing), longest line %llu; static RAM %u B, stack high-water %u B, margin %d B\n",
              host_results.size(), static_cast<unsigned long long>(f.busy_cycles),
              static_cast<unsigned long long>(f.worst_line_cycles), run.static_ram, run.stack_high_water,
              run.stack_margin);
  RecordProperty("regions_cycles_per_frame", static_cast<int>(f.busy_cycles));
  // READ Line alone is 120 x 320 x 8 = 307,200 cycles a frame; every line
  // (READ Line and its growing) within the camera's line period.
  EXPECT_GT(f.busy_cycles, 307200u);
  EXPECT_LT(f.worst_line_cycles, host::simavr::CameraTiming{}.line_cycles);
  // RAM: the stack never reaches the static data (the bus's share: the
  // bus test).
  EXPECT_GE(run.stack_margin, 20);
}

TEST(SimavrVision, GridBenchImageGivesTheSameRegionsAndTimesTheGrid) {
  host::world::CameraFrame frame = host::vision::busy_field_frame(1);
  auto run = host::vision::run_vision_simavr(host::vision::vision_grid_bench_elf(), frame.stream, 2);
  ASSERT_EQ(run.frames.size(), 2u);
  auto expected = sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4));
  auto got = sorted(run.frames[1].results);
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(key(got[i]), key(expected[i])) << "result " << i;
  const host::vision::SimavrRegionFrame& f = run.frames[1];
  std::printf("vision_grid_bench simavr: grid frame (test pattern) %llu busy cycles; static RAM %u B, margin %d B\n",
              static_cast<unsigned long long>(f.grid_cycles), run.static_ram, run.stack_margin);
  RecordProperty("grid_cycles_per_frame", static_cast<int>(f.grid_cycles));
  EXPECT_GT(f.grid_cycles, 100000u);
  EXPECT_LE(f.grid_cycles, 533000u);
  EXPECT_GE(run.stack_margin, 40);
}

// Patches of random colours, a few pixels to a few dozen wide: lines with
// more than 20 runs (dropped), more regions growing than 20 (dropped),
// merges, noise specks finishing every line - every path of the AVR's
// assembly (the run encoder, connect_runs) against the host build's C.
std::vector<uint8_t> patch_noise_stream(uint32_t seed) {
  uint32_t state = seed;
  auto next = [&state]() {
    state = state * 1103515245u + 12345u;
    return (state >> 16) & 0x7FFF;
  };
  // Nibble codes (Y, Cr, Cb) the default LUT gives classes, and one it does not.
  const uint8_t colours[][3] = {{7, 6, 6}, {14, 8, 8}, {9, 12, 4}, {1, 8, 8}, {10, 4, 12}, {12, 8, 2}, {3, 12, 12}};
  std::vector<uint8_t> stream;
  stream.reserve(120 * 320);
  for (int y = 0; y < 120; ++y) {
    int colour = next() % 7, left = 0;
    const int widest = y < 60 ? 6 : 40;  // the top half: many runs a line; the bottom: long ones that merge
    for (int pair = 0; pair < 80; ++pair) {
      if (left-- <= 0) {
        colour = next() % 7;
        left = 1 + next() % widest;
      }
      const uint8_t* c = colours[colour];
      uint8_t y0 = c[0], y1 = (next() % 4 == 0) ? colours[next() % 7][0] : c[0];  // a pair's pixels may differ
      stream.insert(stream.end(), {c[2], y0, c[1], y1});
    }
  }
  return stream;
}

TEST(SimavrVision, PatchNoiseGivesTheHostBuildsRegions) {
  host::simavr::CameraTiming slow;
  slow.line_cycles = 40000;  // every line's growing in time, whatever the noise
  for (uint32_t seed : {1u, 2u}) {
    std::vector<uint8_t> stream = patch_noise_stream(seed);
    auto run = host::vision::run_vision_simavr(host::vision::vision_fw_elf(), stream, 1, slow);
    ASSERT_EQ(run.frames.size(), 1u);
    ASSERT_EQ(run.late_lines, 0);
    auto expected = sorted(host::vision::stream_regions(stream, vision_fw::kDefaultLut, 4));
    ASSERT_EQ(expected.size(), vision_fw::kMaxResults) << "the noise should fill the results";
    auto got = sorted(run.frames[0].results);
    ASSERT_EQ(got.size(), expected.size()) << "seed " << seed;
    for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(key(got[i]), key(expected[i])) << "seed " << seed << " result " << i;
  }
}

// Lines built to meet every path of READ Line's block hints and the AVR
// encoder that follows them (run_encoder.hpp): run boundaries at each
// offset in a block (4k .. 4k + 3), in block 0 and at x 159; a line of one
// class (only hint 40 ends it); 1 to 40 runs, unknown ones among them, so
// lines with 9, 10, 11 and more known runs (the plain scan from the 11th
// on) and more than 20 (dropped); a run of one pixel after a block's last
// pixel; many short runs first, whose records overwrite the hints of blocks
// still to come (the AVR must have left the hints by then). Each line is
// held for 3 lines so that its runs grow regions.
std::vector<uint8_t> block_hint_stream(uint32_t seed) {
  uint32_t state = seed;
  auto next = [&state](uint32_t n) {
    state = state * 1103515245u + 12345u;
    return ((state >> 16) & 0x7FFF) % n;
  };
  // (Y, Cr, Cb): two pixels of a pair share Cr and Cb, so a boundary
  // between them (odd x) takes two codes of the grey chroma: black, an
  // unknown grey, white. The others: green, orange, cyan, yellow, magenta.
  const uint8_t grey[][3] = {{1, 8, 8}, {6, 8, 8}, {14, 8, 8}};
  const uint8_t colour[][3] = {{7, 6, 6}, {9, 12, 4}, {10, 4, 12}, {12, 8, 2}, {3, 12, 12}};
  std::vector<uint8_t> stream;
  stream.reserve(120 * 320);
  std::vector<int> code(160);
  for (int y = 0; y < 120; y += 3) {
    std::vector<int> bounds;  // x where a run starts, after 0
    const int kind = y / 3 % 8;
    if (kind == 0) {
      // one class, or one boundary at 1, 2, 3, 4, 5, 158 or 159
      const int at[] = {0, 1, 2, 3, 4, 5, 158, 159};
      if (at[next(8)] != 0) bounds.push_back(at[next(8) % 7 + 1]);
    } else if (kind == 1) {
      for (int x = 4; x < 160; x += 4) bounds.push_back(x + static_cast<int>(next(4)));  // each block one, any offset
    } else if (kind == 3) {
      // 11 to 22 runs in the first pixels (their records reach the hints
      // of blocks not read yet), then boundaries far right
      const int dense = 11 + static_cast<int>(next(12));
      for (int x = 1; x <= dense; ++x) bounds.push_back(x + (x > 6 ? x - 6 : 0));
      for (int k = 0, far = 1 + static_cast<int>(next(4)); k < far; ++k) bounds.push_back(100 + 15 * k + static_cast<int>(next(15)));
    } else {
      const int runs = kind == 2 ? 10 + static_cast<int>(next(3)) : 1 + static_cast<int>(next(kind == 7 ? 40 : 24));
      while (static_cast<int>(bounds.size()) < runs - 1) bounds.push_back(1 + static_cast<int>(next(159)));
      std::sort(bounds.begin(), bounds.end());
      bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
    }
    bounds.push_back(160);
    // A run's code: grey when one of its ends falls inside a pair; a
    // neighbour's code differs, so every boundary is a class change.
    int from = 0, last = -1;
    for (int to : bounds) {
      bool in_pair = (from % 2) == 1 || (to % 2) == 1;
      int c;
      do {
        c = in_pair ? static_cast<int>(next(3)) : 3 + static_cast<int>(next(8));  // 0..2 grey, 3..7 colour, 8..10 grey
        if (c >= 8) c -= 8;
      } while (c == last);
      for (int x = from; x < to; ++x) code[x] = c;
      last = c;
      from = to;
    }
    auto nibbles = [&](int x) { return code[x] < 3 ? grey[code[x]] : colour[code[x] - 3]; };
    for (int repeat = 0; repeat < 3; ++repeat) {
      for (int pair = 0; pair < 80; ++pair) {
        const uint8_t* a = nibbles(2 * pair);
        const uint8_t* b = nibbles(2 * pair + 1);
        stream.insert(stream.end(), {a[2], a[0], a[1], b[0]});
      }
    }
  }
  return stream;
}

TEST(SimavrVision, BlockHintPathsGiveTheHostBuildsRegions) {
  host::simavr::CameraTiming slow;
  slow.line_cycles = 40000;
  int fallback_lines = 0, one_class_lines = 0;
  for (uint32_t seed : {1u, 2u, 3u, 4u}) {
    std::vector<uint8_t> stream = block_hint_stream(seed);
    // What the stream holds, counted on the host build's classes: lines
    // whose 11th known run sends the AVR's encoder to its plain scan, and
    // lines of one class.
    std::vector<uint8_t> classes(160);
    for (int y = 0; y < 120; ++y) {
      for (int x = 0; x < 160; ++x) {
        const uint8_t* b = &stream[static_cast<size_t>(y) * 320 + 4 * (x / 2)];
        classes[x] = vision_fw::lut_class(vision_fw::kDefaultLut.entry,
                                          vision_fw::colour_code(x % 2 ? b[3] : b[1], b[2], b[0]));
      }
      int known = 0, changes = 0;
      for (int x = 0; x < 160; ++x) {
        if (x > 0 && classes[x] != classes[x - 1]) ++changes;
        if ((x == 0 || classes[x] != classes[x - 1]) && classes[x] != vision_fw::kUnknown) ++known;
      }
      if (known > 10) ++fallback_lines;
      if (changes == 0) ++one_class_lines;
    }
    auto run = host::vision::run_vision_simavr(host::vision::vision_fw_elf(), stream, 1, slow);
    ASSERT_EQ(run.frames.size(), 1u);
    ASSERT_EQ(run.late_lines, 0);
    auto expected = sorted(host::vision::stream_regions(stream, vision_fw::kDefaultLut, 4));
    auto got = sorted(run.frames[0].results);
    ASSERT_EQ(got.size(), expected.size()) << "seed " << seed;
    for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(key(got[i]), key(expected[i])) << "seed " << seed << " result " << i;
  }
  EXPECT_GT(fallback_lines, 40) << "lines with more than 10 known runs";
  EXPECT_GT(one_class_lines, 10) << "lines of one class";
}

// READ Line samples each byte 3..5 cycles into its 8 (the HREF poll's 0..2
// cycles of lag): data up to 3 cycles late or 2 early against HREF still
// reads right; 4 cycles late the first read lands before its byte, 3 early
// the last one after it.
TEST(SimavrVision, ReadLineHasThreeCyclesOfMarginLateAndTwoEarly) {
  host::world::CameraFrame frame = host::vision::busy_field_frame(1);
  auto expected = sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4));
  for (int delay : {-3, -2, 3, 4}) {
    host::simavr::CameraTiming t;
    t.data_delay_cycles = delay;
    auto run = host::vision::run_vision_simavr(host::vision::vision_fw_elf(), frame.stream, 1, t);
    ASSERT_EQ(run.frames.size(), 1u);
    auto got = sorted(run.frames[0].results);
    bool same = got.size() == expected.size();
    for (size_t i = 0; same && i < got.size(); ++i) same = key(got[i]) == key(expected[i]);
    EXPECT_EQ(same, delay == -2 || delay == 3) << "data " << delay << " cycles after HREF";
  }
}

TEST(SimavrVision, LinesComingFasterThanTheyAreProcessedAreCounted) {
  // 4,000-cycle lines: READ Line takes 2,560 of them, so a line after one
  // with many runs to grow is late; the frame goes on with the next.
  host::simavr::CameraTiming fast;
  fast.line_cycles = 4000;
  host::vision::SimavrVisionRun run =
      host::vision::run_vision_simavr(host::vision::vision_fw_elf(), host::vision::busy_field_frame(2).stream, 2, fast);
  ASSERT_EQ(run.frames.size(), 2u);
  EXPECT_GT(run.late_lines, 10);
  for (const auto& f : run.frames) EXPECT_LE(f.results.size(), vision_fw::kMaxResults);
  EXPECT_GE(run.stack_margin, 40);
}

TEST(SimavrVision, EdgeClusteringOnTheAvrCoreGivesTheHostBuildsSegments) {
  host::world::CameraFrame frame = host::vision::busy_field_frame(1);
  // 100,000-cycle lines: the edge clustering's C takes some 64,000 cycles a
  // line on the AVR (docs/vision_fw.md), up to 95,000.
  host::simavr::CameraTiming slow;
  slow.line_cycles = 100000;
  auto frames = host::vision::run_edges_simavr(frame.stream, 2, slow);
  ASSERT_EQ(frames.size(), 2u);
  auto host_segments = host::vision::stream_edges(frame.stream, vision_fw::EdgeSettings{6, 4});
  ASSERT_GE(host_segments.size(), 8u) << "the busy view has goal posts, a crossbar, lines";
  auto k = [](const vision_fw::EdgeResult& r) { return std::make_tuple(r.x0, r.y0, r.x1, r.y1, r.direction, r.pixels); };
  for (const auto& f : frames) {
    ASSERT_EQ(f.segments.size(), host_segments.size());
    for (size_t i = 0; i < f.segments.size(); ++i) EXPECT_EQ(k(f.segments[i]), k(host_segments[i])) << i;
  }
  std::printf("vision_edges_bench simavr: busy scene, %zu segments, %llu busy cycles a frame, longest line %llu\n",
              host_segments.size(), static_cast<unsigned long long>(frames[1].busy_cycles),
              static_cast<unsigned long long>(frames[1].worst_line_cycles));
  EXPECT_LT(frames[1].worst_line_cycles, slow.line_cycles);
}

TEST(SimavrVision, ImagesWithoutAVisionStateAreRefused) {
  EXPECT_THROW(host::vision::run_vision_simavr(host::simavr::avr_image_dir() + "/io_fw.elf",
                                               std::vector<uint8_t>(120 * 320), 1),
               std::runtime_error);
}

TEST(SimavrVision, CameraPartRejectsTimingsThatDoNotFit) {
  mcu::host::Scheduler scheduler;
  host::simavr::AvrChip chip(scheduler, host::simavr::avr_image_dir() + "/vision_fw.elf", "vision");
  host::simavr::CameraTiming t;
  t.line_cycles = 2000;  // shorter than 320 bytes of 8 cycles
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
  EXPECT_EQ(part.port_bits(10 * line + 8 * 5 + 7), 0x08 | 5 << 4);  // byte 5's last cycle
  EXPECT_EQ(part.port_bits(10 * line + 8 * 6), 0x08 | 6 << 4);
  EXPECT_EQ(part.port_bits(10 * line + 8 * 320), 0x00);            // HREF low after 320 bytes
  EXPECT_EQ(part.port_bits(11 * line + 8), 0x08 | (321 % 16) << 4);  // line 1, byte 1
}

}  // namespace
