// The module's edges image (build/avr/vision_fw_edges.elf: vision_fw built
// with -DVISION_FW_EDGES=1) in simavr on the virtual bus, the simulated
// camera on its pins at the image's clock (CLKRC 5: a byte every 24 cycles,
// 42,000-cycle lines): its frames of segments read over the bus through the
// window equal the host build's edge clustering of the same stream, over
// one camera frame or many (a band of lines a camera frame), never more
// than 16; what it refuses; the stack under the bus's interrupts; its
// EEPROM area (edge_threshold in it) kept across resets; its frames under
// a robot's control period's traffic, the headers followed in the top
// half (docs/vision_fw.md "The edges on the bus").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <tuple>
#include <vector>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/vision/bus_edges.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/simavr_frames.hpp"
#include "host/simavr/pin_meter.hpp"
#include "host/world/camera.hpp"
#include "mcu/dxl/eeprom_image.hpp"
#include "support/control_period.hpp"
#include "support/packets.hpp"
#include "support/simavr_vision_on_bus.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/edges.hpp"

namespace {

using mcu::host::kMs;
namespace reg = vision_fw::reg;
using Segment = vision_fw::EdgeResult;

std::tuple<int, int, int, int, int, int> key(const Segment& s) {
  return std::make_tuple(s.x0, s.y0, s.x1, s.y1, s.direction, s.pixels);
}
std::vector<std::tuple<int, int, int, int, int, int>> keys(const std::vector<Segment>& segments) {
  std::vector<std::tuple<int, int, int, int, int, int>> out;
  for (const Segment& s : segments) out.push_back(key(s));
  return out;  // in the results' order: the window's is the host build's
}

// A stream from a scene (x, y) -> Y, Cr, Cb nibbles; a pixel pair's Cr and
// Cb are its left pixel's (the unit tests' stream_of).
struct Nibbles {
  uint8_t y, cr, cb;
};
constexpr Nibbles kGreen = {6, 5, 6}, kWhite = {13, 8, 8}, kOrange = {9, 12, 4};
std::vector<uint8_t> stream_of(const std::function<Nibbles(int, int)>& scene) {
  std::vector<uint8_t> s(120 * 320);
  for (int y = 0; y < 120; ++y)
    for (int p = 0; p < 80; ++p) {
      Nibbles a = scene(2 * p, y), b = scene(2 * p + 1, y);
      uint8_t* o = &s[static_cast<size_t>(y) * 320 + 4 * p];
      o[0] = a.cb, o[1] = a.y, o[2] = a.cr, o[3] = b.y;
    }
  return s;
}

// vision_run's default view: 1 m behind the centre spot, facing the goal
// 20 deg down, the ball 1 m ahead (the field's lines seen edge-on: lines of
// 150 edge points that outlast a camera line).
std::vector<uint8_t> default_view() {
  host::world::CameraScene scene;
  scene.ball[2] = scene.geometry.ball_diameter / 2;
  auto pose = host::world::camera_looking(-1.0, 0, 0.57, 0, 20 * 3.14159265358979323846 / 180);
  return host::world::render(host::world::pinhole_camera(), pose, scene, host::world::CameraNoise{}).stream;
}

void expect_host_segments(const host::vision::SimavrEdgesRun& run, const std::vector<uint8_t>& stream, uint8_t threshold,
                          uint8_t min_pixels, const char* what) {
  const auto expected = host::vision::stream_edges(stream, vision_fw::EdgeSettings{threshold, min_pixels});
  EXPECT_LE(run.result_count, vision_fw::kMaxEdgeResults) << what;
  EXPECT_EQ(run.result_count, run.segments.size()) << what;
  EXPECT_EQ(keys(run.segments), keys(expected)) << what;
  std::printf("vision_fw_edges simavr, %s: %zu segments (host %zu); %llu busy cycles a frame of segments over %llu camera "
              "frame(s), longest stretch %llu; late_lines %u; static RAM %u B, stack high-water %u B, margin %d B\n",
              what, run.segments.size(), expected.size(), static_cast<unsigned long long>(run.busy_cycles),
              static_cast<unsigned long long>(run.camera_frames), static_cast<unsigned long long>(run.worst_line_cycles),
              run.late_lines, run.static_ram, run.stack_high_water, run.stack_margin);
}

TEST(SimavrVisionEdges, TheBusyViewsSegmentsReadOverTheBusAreTheHostBuildsInOneCameraFrame) {
  const auto stream = host::vision::busy_field_frame(1).stream;
  auto run = host::vision::run_edges_simavr_bus(stream);
  expect_host_segments(run, stream, vision_fw::EdgesImage::kThreshold, 4, "busy view");
  EXPECT_EQ(run.segments.size(), vision_fw::kMaxEdgeResults) << "the busy view has more than 16";
  EXPECT_EQ(run.camera_frames, 1u) << "every line's edges within its 42,000-cycle line";
  EXPECT_EQ(run.late_lines, 0);
  EXPECT_GT(run.stack_margin, 0);
}

TEST(SimavrVisionEdges, LinesThatOutlastACameraLineEndABandAndTheNextCameraFrameGoesOn) {
  // The default view's edge-on field lines take 50,000-60,000 cycles: each
  // ends a band, and the next camera frame takes the line it lost. The
  // segments are still the host build's.
  const auto stream = default_view();
  auto run = host::vision::run_edges_simavr_bus(stream);
  expect_host_segments(run, stream, vision_fw::EdgesImage::kThreshold, 4, "default view");
  EXPECT_GT(run.camera_frames, 1u);
  EXPECT_LE(run.camera_frames, 6u);
  EXPECT_GT(run.late_lines, 0) << "each band's end counted";
  EXPECT_GT(run.worst_line_cycles, host::vision::edges_camera_timing().line_cycles) << "a line longer than a camera line";
}

TEST(SimavrVisionEdges, ShortCameraLinesGiveTheSameSegmentsOverManyCameraFrames) {
  // Lines of 24,000 cycles (7,680 of them READ Line's): most of the busy
  // view's lines end a band; the frame of segments spans dozens of camera
  // frames and equals the host build's.
  host::simavr::CameraTiming timing = host::vision::edges_camera_timing();
  timing.line_cycles = 24000;
  const auto stream = host::vision::busy_field_frame(1).stream;
  auto run = host::vision::run_edges_simavr_bus(stream, vision_fw::EdgesImage::kThreshold, 4, timing);
  expect_host_segments(run, stream, vision_fw::EdgesImage::kThreshold, 4, "busy view, 24,000-cycle lines");
  EXPECT_GT(run.camera_frames, 10u);
  EXPECT_GT(run.stack_margin, 0);
}

TEST(SimavrVisionEdges, TestPatternsAndSettingsGiveTheHostBuildsSegments) {
  // Boundaries at 0, 30, 90 and 135 degrees, a white band and an orange
  // disc: thick, slanted, short and curved edges.
  const auto stream = stream_of([](int x, int y) {
    if (x < 20) return kGreen;
    if (x < 24) return kWhite;                                        // a vertical band
    if (y > 100) return kWhite;                                       // a horizontal boundary
    if (std::hypot(x - 110, y - 40) < 15) return kOrange;             // a disc
    if (x > 60 && x < 90 && y > 0.577 * (x - 60) + 50) return kWhite;  // 30 degrees
    if (x + y > 190) return kWhite;                                   // 135 degrees
    return kGreen;
  });
  auto run = host::vision::run_edges_simavr_bus(stream);
  expect_host_segments(run, stream, vision_fw::EdgesImage::kThreshold, 4, "test pattern");
  EXPECT_GE(run.segments.size(), 6u);
  // Other settings through the registers: a higher threshold, every segment.
  auto other = host::vision::run_edges_simavr_bus(stream, 12, 0);
  expect_host_segments(other, stream, 12, 0, "test pattern, threshold 12, min_pixels 0");
}

TEST(SimavrVisionEdges, NeverMoreThanSixteenSegments) {
  // 48 short slanted strokes: more segments finish than the list holds; the
  // 16 of most points are kept, as on the host.
  const auto stream = stream_of([](int x, int y) {
    int cx = x % 20, cy = y % 20;
    return cx > 4 && cx < 8 && cy > 2 + cx && cy < 12 + cx ? kWhite : kGreen;
  });
  const auto all = host::vision::stream_edges(stream, vision_fw::EdgeSettings{vision_fw::EdgesImage::kThreshold, 0});
  ASSERT_EQ(all.size(), vision_fw::kMaxEdgeResults);
  auto run = host::vision::run_edges_simavr_bus(stream, vision_fw::EdgesImage::kThreshold, 0);
  expect_host_segments(run, stream, vision_fw::EdgesImage::kThreshold, 0, "48 strokes");
  EXPECT_EQ(run.result_count, vision_fw::kMaxEdgeResults);
}

// The edges image on the bus with the busy view, for the register and
// stack tests.
class SimavrVisionEdgesBus : public SimavrVisionOnBus {
 protected:
  SimavrVisionEdgesBus() : SimavrVisionOnBus(vision_fw_edges_image()) {}
  using SimavrVisionOnBus::read_byte;
  uint8_t read_byte(uint8_t id, uint8_t address) {
    uint8_t v = 0xEE;
    EXPECT_EQ(master.read(id, address, 1, &v), dxl::Result::kOk) << "address " << int(address);
    return v;
  }
  // Waits for frame_counter to move, then reads the segments (in the blanking).
  host::vision::BusSegments next_segments(uint8_t id = kId) {
    host::vision::BusSegments got;
    for (int attempts = 0; attempts < 4; ++attempts) {
      uint8_t start = read_byte(id, reg::frame_counter);
      while (read_byte(id, reg::frame_counter) == start) run_for(2 * kMs);
      got = host::vision::read_bus_segments(master, id);
      if (got.result == dxl::Result::kOk && !got.torn) break;
    }
    return got;
  }
  // The next frame of segments read over the bus is the host build's of
  // the busy view with `settings`.
  void expect_next_segments_are_the_host_builds(
      vision_fw::EdgeSettings settings = vision_fw::EdgeSettings{vision_fw::EdgesImage::kThreshold, 4}, uint8_t id = kId) {
    host::vision::BusSegments got = next_segments(id);
    ASSERT_EQ(got.result, dxl::Result::kOk);
    ASSERT_FALSE(got.torn);
    EXPECT_LE(got.count, vision_fw::kMaxEdgeResults);
    EXPECT_EQ(keys(got.segments), keys(host::vision::stream_edges(host::vision::busy_field_frame(1).stream, settings)));
  }
};

TEST_F(SimavrVisionEdgesBus, IsTheVisionModuleWithAlgorithm2FromReset) {
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
  uint16_t model = 0;
  ASSERT_EQ(master.read_word(kId, reg::model_number, model), dxl::Result::kOk);
  EXPECT_EQ(model, vision_fw::kModelNumber);
  EXPECT_EQ(read_byte(reg::algorithm), vision_fw::kEdges) << "how a master tells the images apart";
  EXPECT_EQ(read_byte(reg::edge_threshold), vision_fw::EdgesImage::kThreshold);
  EXPECT_EQ(read_byte(reg::min_pixels), 4);
  EXPECT_EQ(read_byte(reg::lut_status), 1) << "the same LUT block and its checksum";
}

TEST_F(SimavrVisionEdgesBus, RefusesWhatItCannotRunAndGoesOn) {
  for (uint8_t bad : {uint8_t(vision_fw::kRegions), uint8_t(vision_fw::kGrid), uint8_t(3), uint8_t(255)}) {
    ASSERT_EQ(master.write_byte(kId, reg::algorithm, bad), dxl::Result::kOk);
    EXPECT_EQ(master.last_error(), dxl::kRangeError) << int(bad);
  }
  for (uint8_t bad : {uint8_t(0), uint8_t(vision_fw::EdgesImage::kThresholdMax + 1)}) {
    ASSERT_EQ(master.write_byte(kId, reg::edge_threshold, bad), dxl::Result::kOk);
    EXPECT_EQ(master.last_error(), dxl::kRangeError) << int(bad);
  }
  ASSERT_EQ(master.write_byte(kId, reg::result_index, 24), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), dxl::kRangeError);
  EXPECT_EQ(read_byte(reg::algorithm), vision_fw::kEdges);
  EXPECT_EQ(read_byte(reg::edge_threshold), vision_fw::EdgesImage::kThreshold);
  EXPECT_EQ(read_byte(reg::result_index), 0);
  // Frames of segments go on, the list the host build's.
  expect_next_segments_are_the_host_builds();
}

TEST_F(SimavrVisionEdgesBus, TheWindowIsSevenByteRecordsAndZerosPastTheLast) {
  host::vision::BusSegments got = next_segments();
  ASSERT_EQ(got.result, dxl::Result::kOk);
  ASSERT_FALSE(got.torn);
  ASSERT_EQ(got.count, vision_fw::kMaxEdgeResults);
  // One 32-byte READ from record 11: records 11-14 and record 15's first 4
  // bytes; from record 14: 14, 15 and zeros.
  uint8_t start = read_byte(reg::frame_counter);
  uint8_t window[vision_fw::kWindowSize];
  ASSERT_EQ(master.write_byte(kId, reg::result_index, 11), dxl::Result::kOk);
  ASSERT_EQ(master.read(kId, reg::results, sizeof window, window), dxl::Result::kOk);
  for (int r = 0; r < 4; ++r) EXPECT_EQ(key(host::vision::segment_of_window(window + 7 * r)), key(got.segments[11 + r]));
  EXPECT_EQ(window[28], got.segments[15].x0);
  EXPECT_EQ(window[31], got.segments[15].y1);
  ASSERT_EQ(master.write_byte(kId, reg::result_index, 14), dxl::Result::kOk);
  ASSERT_EQ(master.read(kId, reg::results, sizeof window, window), dxl::Result::kOk);
  EXPECT_EQ(key(host::vision::segment_of_window(window + 7)), key(got.segments[15]));
  for (int i = 14; i < 32; ++i) EXPECT_EQ(window[i], 0) << "byte " << i;
  EXPECT_EQ(read_byte(reg::frame_counter), start) << "all in one blanking";
}

TEST_F(SimavrVisionEdgesBus, AnsweredWritesAndWindowReadsThroughFramesOfSegmentsKeepTheStackClear) {
  // The deepest the interrupts go (as for the grid image): WRITEs answered
  // at return delay 0 and window READs back to back for two camera frames,
  // on top of the edges' lines. Such traffic takes most of the CPU: the
  // busy view's heavy lines then outlast a camera line each (a band of one
  // line a camera frame there); once it stops, the frame of segments goes
  // on and is the host build's.
  ASSERT_EQ(master.write_byte(kId, reg::return_delay_time, 0), dxl::Result::kOk);
  const mcu::host::Time end = scheduler.now() + 800 * kMs;
  int answered = 0;
  uint8_t window[vision_fw::kWindowSize];
  uint8_t index = 0;
  while (scheduler.now() < end) {
    answered += master.write_byte(kId, reg::result_index, index) == dxl::Result::kOk;
    answered += master.read(kId, reg::results, sizeof window, window) == dxl::Result::kOk;
    index = static_cast<uint8_t>((index + 4) % vision_fw::kMaxEdgeResults);
  }
  EXPECT_GT(answered, 100);
  std::printf("vision_fw_edges under answered traffic: %d transactions in 800 ms, %u band ends; static RAM %u B, stack "
              "high-water %u B, margin %d B\n",
              answered, read_byte(reg::late_lines), chip->static_ram(), chip->stack_high_water(), chip->stack_margin());
  EXPECT_GE(chip->stack_margin(), 8);
  const mcu::host::Time quiet = scheduler.now();
  expect_next_segments_are_the_host_builds();
  std::printf("  the frame of segments ended %.0f ms after the traffic\n", static_cast<double>(scheduler.now() - quiet) / kMs);
}

TEST_F(SimavrVisionEdgesBus, PacketsCutByLineReadsAreDroppedNeverExecuted) {
  // As the grid image's flood: min_pixels only ever takes 7.
  flood_with_cut_writes(400 * kMs);
  EXPECT_GT(chip->overruns(), 10u) << "the flood should have met line reads";
  run_for(5 * kMs);
  EXPECT_EQ(read_byte(reg::min_pixels), 7);
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
  std::printf("vision_fw_edges flood: %llu bytes lost to line reads; stack high-water %u B, margin %d B\n",
              static_cast<unsigned long long>(chip->overruns()), chip->stack_high_water(), chip->stack_margin());
  EXPECT_GE(chip->stack_margin(), 16);
}

// The edges image's EEPROM area (dxl::EepromImage, as vision_fw's: 0-19,
// edge_threshold at 19, and a check byte). Each camera frame's main loop
// saves what the EEPROM is ready for (on the chip a byte, 8.5 ms; simavr's
// EEPROM takes no time); the chip starts from its factory defaults' image
// (as a first save leaves it), so a save rewrites the bytes changed and
// the check byte alone.
class SimavrVisionEdgesEeprom : public SimavrVisionEdgesBus {
 protected:
  using Image = dxl::EepromImage<vision_fw::ControlTable>;
  SimavrVisionEdgesEeprom() {
    uint8_t defaults[Image::kSize] = {};
    EXPECT_EQ(master.read(kId, 0, Image::kSize, defaults), dxl::Result::kOk);
    factory.assign(512, 0xFF);
    for (uint8_t a = 0; a < Image::kSize; ++a) factory[a] = defaults[a];
    factory[Image::kSize] = check_of(factory);
    chip->power_off();
    EXPECT_TRUE(chip->load_eeprom(factory));
    chip->power_on();
    run_for(5 * kMs);
  }
  static uint8_t check_of(const std::vector<uint8_t>& image) { return Image::check_of(image.data()); }
  std::vector<uint8_t> area() const {
    std::vector<uint8_t> out;
    for (uint8_t a = 0; a <= Image::kSize; ++a) out.push_back(chip->eeprom(a));
    return out;
  }
  // Until the stored image holds `value` at `address` and its check (at
  // the next camera frame's main loop, 370 ms).
  bool saved(uint8_t address, uint8_t value) {
    for (int i = 0; i < 100; ++i) {
      std::vector<uint8_t> image = area();
      if (image[address] == value && image[Image::kSize] == check_of(image)) return true;
      run_for(50 * kMs);
    }
    return false;
  }
  void power_cycle_with(const std::vector<uint8_t>& eeprom) {
    chip->power_off();
    ASSERT_TRUE(chip->load_eeprom(eeprom));
    chip->power_on();
    run_for(5 * kMs);
  }
  std::vector<uint8_t> factory;
};

TEST_F(SimavrVisionEdgesEeprom, TheEdgeThresholdAndTheSettingsSurviveAResetAndTheSegmentsFollowThem) {
  EXPECT_EQ(factory[reg::algorithm], vision_fw::kEdges);
  EXPECT_EQ(factory[reg::edge_threshold], vision_fw::EdgesImage::kThreshold);
  const uint8_t settings[] = {0, 12};  // min_pixels, edge_threshold
  ASSERT_EQ(master.write(kId, reg::min_pixels, settings, 2), dxl::Result::kOk);
  ASSERT_EQ(master.write_byte(kId, reg::id, 201), dxl::Result::kOk);
  ASSERT_TRUE(saved(reg::id, 201));
  std::vector<uint8_t> eeprom(512);
  for (uint16_t a = 0; a < 512; ++a) eeprom[a] = chip->eeprom(a);
  EXPECT_EQ(eeprom[reg::edge_threshold], 12);
  EXPECT_EQ(eeprom[reg::min_pixels], 0);
  power_cycle_with(eeprom);
  master.retries = 2;
  EXPECT_NE(master.ping(kId), dxl::Result::kOk) << "the factory id";
  master.retries = 100;
  ASSERT_EQ(master.ping(201), dxl::Result::kOk);
  uint8_t got[3] = {};
  ASSERT_EQ(master.read(201, reg::algorithm, 3, got), dxl::Result::kOk);
  EXPECT_EQ(got[0], vision_fw::kEdges);
  EXPECT_EQ(got[1], 0);
  EXPECT_EQ(got[2], 12);
  // The first frame of segments after the reset is the host build's with
  // the stored settings.
  expect_next_segments_are_the_host_builds(vision_fw::EdgeSettings{12, 0}, 201);
  std::printf("vision_fw_edges: the EEPROM area (%u B and its check) back after a reset, edge_threshold 12; "
              "stack margin %d B\n",
              unsigned(Image::kSize), chip->stack_margin());
}

TEST_F(SimavrVisionEdgesEeprom, ACorruptImageOrTheOtherImagesBootsWithTheFactoryDefaults) {
  std::vector<std::vector<uint8_t>> corrupt(4, factory);
  corrupt[0][reg::edge_threshold] = 12;  // a byte changed: the check fails
  corrupt[1][Image::kSize] ^= 0x80;      // the check byte
  corrupt[2][reg::edge_threshold] = 91;  // the check holds, the range does not
  corrupt[2][Image::kSize] = check_of(corrupt[2]);
  corrupt[3][reg::algorithm] = vision_fw::kRegions;  // vision_fw's image: algorithm 0, threshold 3
  corrupt[3][reg::edge_threshold] = vision_fw::GridImage::kThreshold;
  corrupt[3][Image::kSize] = check_of(corrupt[3]);
  for (size_t i = 0; i < corrupt.size(); ++i) {
    power_cycle_with(corrupt[i]);
    EXPECT_EQ(master.ping(kId), dxl::Result::kOk) << "case " << i;
    EXPECT_EQ(read_byte(reg::algorithm), vision_fw::kEdges) << "case " << i;
    EXPECT_EQ(read_byte(reg::edge_threshold), vision_fw::EdgesImage::kThreshold) << "case " << i;
    const uint8_t start = read_byte(reg::frame_counter);
    uint8_t now = start;
    for (int t = 0; t < 200 && now == start; ++t) {
      run_for(5 * kMs);
      now = read_byte(reg::frame_counter);
    }
    EXPECT_NE(now, start) << "case " << i << ": frames of segments run";
  }
}

TEST_F(SimavrVisionEdgesEeprom, AWriteTheRangeCheckRefusesStoresNothing) {
  const std::vector<uint8_t> before = area();
  for (const test::Bytes& w : {test::Bytes{reg::algorithm, vision_fw::kGrid}, test::Bytes{reg::edge_threshold, 91},
                               test::Bytes{reg::edge_threshold, 0}, test::Bytes{reg::id, 254},
                               test::Bytes{reg::min_pixels, 9, 0}}) {
    ASSERT_EQ(master.write(kId, w[0], &w[1], static_cast<uint8_t>(w.size() - 1)), dxl::Result::kOk);
    EXPECT_EQ(master.last_error(), dxl::kRangeError) << "address " << int(w[0]);
  }
  run_for(800 * kMs);  // two camera frames' main loops
  EXPECT_EQ(area(), before) << "nothing stored";
  EXPECT_EQ(read_byte(reg::edge_threshold), vision_fw::EdgesImage::kThreshold);
}

// Under the control period's traffic, 4 ms of every 10 (the attacker's
// bus), for 4 s: the top half follows the others' headers and the
// SYNC_WRITE's blocks (some 50 cycles a byte), but the busy view's
// heaviest lines (37,861 cycles of the 42,000-cycle line with the bus
// idle) cannot give the traffic's 10 % of the CPU, and the bytes that
// come during a line's READ Line (7,680 cycles, interrupts off) are lost:
// bands end early and a frame of segments spans some camera frames
// (measured, docs/vision_fw.md "The edges on the bus"). Asserted: frames of
// segments still end (a frame of segments in the 4 s), the module answers between the others' packets, the
// stack keeps its margin, and once the traffic stops the frame of segments
// is the host build's.
TEST_F(SimavrVisionEdgesBus, UnderARobotsControlPeriodsTrafficFramesOfSegmentsGoOnAndStayTheHostBuilds) {
  host::simavr::PinMeter frame_done(*chip, 'B', 1);
  const test::Bytes period = test::control_period_traffic();
  const uint8_t late_before = read_byte(reg::late_lines);
  const uint64_t lost_before = chip->overruns();
  master.retries = 0;
  int polls = 0, answered = 0;
  for (int p = 0; p < 400; ++p) {  // four seconds: some 11 camera frames
    test::send_all(master_port, period);
    ++polls;
    uint8_t counter = 0;
    answered += master.read(kId, reg::frame_counter, 1, &counter) == dxl::Result::kOk;
    run_for(4 * kMs);
  }
  master_port.discard_input();
  const double frame_lines = 140.0;
  const double line = static_cast<double>(host::vision::edges_camera_timing().line_cycles);
  std::vector<double> apart;  // camera frames between frames of segments' ends
  uint64_t last = 0;
  int ends = 0;
  for (const host::simavr::PinEdge& e : frame_done.edges()) {
    if (!e.level) continue;
    ++ends;
    if (last != 0) apart.push_back(static_cast<double>(e.cycle - last) / line / frame_lines);
    last = e.cycle;
  }
  master.retries = 100;
  const uint8_t late = read_byte(reg::late_lines);
  double worst = 0, sum = 0;
  for (double a : apart) worst = std::max(worst, a), sum += a;
  std::printf("vision_fw_edges under the control period's traffic (%zu bytes each 10 ms) for 4 s, the busy view: %d "
              "frames of segments ended, %.1f camera frames apart (the worst %.1f; 1 with the bus idle); band ends "
              "+%d; %d of %d polls answered; %llu bytes lost to line reads; stack margin %d B\n",
              period.size(), ends, apart.empty() ? 0.0 : sum / static_cast<double>(apart.size()), worst,
              late - late_before, answered, polls, static_cast<unsigned long long>(chip->overruns() - lost_before),
              chip->stack_margin());
  // Measured: 2 ends, 5.0 camera frames apart, 9 band ends; the edges
  // image before the top half's headers (the headers parsed, a SYNC_WRITE
  // at 167 cycles a byte) ended none in the 4 s.
  EXPECT_GE(ends, 1) << "frames of segments go on under the traffic";
  EXPECT_GT(answered, 40) << "its own packets between the others' answered";
  EXPECT_GE(chip->stack_margin(), 8);
  expect_next_segments_are_the_host_builds();
}

}  // namespace
