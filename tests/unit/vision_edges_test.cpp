// vision_fw's on-line edge clustering (thesis 10.2.3) on synthetic streams
// and on the simulated camera's view of the field with known geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "host/vision/frame_feed.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/world/camera.hpp"
#include "vision_fw/edges.hpp"
#include "vision_fw/frames.hpp"

namespace {

using vision_fw::EdgeResult;
constexpr double kPi = 3.14159265358979323846;

struct Nibbles {
  uint8_t y, cr, cb;
};
constexpr Nibbles kGreen = {6, 5, 6}, kWhite = {13, 8, 8};

// A stream from a scene (x, y) -> nibbles; a pixel pair's Cr and Cb are its
// left pixel's.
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

vision_fw::EdgeState run_edges(const std::vector<uint8_t>& stream, uint8_t threshold = 6, uint8_t min_pixels = 8) {
  vision_fw::EdgeState s;
  vision_fw::edges_begin_frame(s, vision_fw::EdgeSettings{threshold, min_pixels});
  for (int y = 0; y < 120; ++y) vision_fw::edges_add_line(s, &stream[static_cast<size_t>(y) * 320]);
  vision_fw::edges_end_frame(s);
  return s;
}

const EdgeResult* longest(const vision_fw::EdgeState& s) {
  const EdgeResult* best = nullptr;
  for (int i = 0; i < s.result_count; ++i)
    if (!best || s.results[i].pixels > best->pixels) best = &s.results[i];
  return best;
}

TEST(VisionEdges, DirectionTableCoversTheCircle) {
  // eq. 10.4 in 16 bins: the bin of (cos, sin) of each bin's centre angle.
  for (int b = 0; b < 16; ++b) {
    double a = b * kPi / 8;
    EXPECT_EQ(vision_fw::edge_direction(static_cast<int8_t>(std::lround(20 * std::cos(a))),
                                        static_cast<int8_t>(std::lround(20 * std::sin(a)))),
              b);
  }
  EXPECT_EQ(vision_fw::edge_direction(4, 1), 1);   // 14.0 degrees: past the first border (11.25)
  EXPECT_EQ(vision_fw::edge_direction(10, 1), 0);  // 5.7 degrees
}

TEST(VisionEdges, AVerticalBoundaryIsOneSegmentTopToBottom) {
  auto s = run_edges(stream_of([](int x, int) { return x < 80 ? kGreen : kWhite; }));
  ASSERT_EQ(s.result_count, 1);
  const EdgeResult& r = s.results[0];
  EXPECT_EQ(r.direction, 0);  // brighter to the right
  EXPECT_NEAR(r.x0, 79, 1);
  EXPECT_NEAR(r.x1, 79, 1);
  EXPECT_EQ(r.y0, 1);  // Roberts' 2x2 block needs the line above
  EXPECT_EQ(r.y1, 119);
  EXPECT_EQ(r.pixels, 119);
  EXPECT_EQ(s.dropped_runs, 0);
}

TEST(VisionEdges, AHorizontalBoundaryKeepsItsEndsByX) {
  auto s = run_edges(stream_of([](int, int y) { return y < 60 ? kWhite : kGreen; }));
  ASSERT_EQ(s.result_count, 1);
  const EdgeResult& r = s.results[0];
  EXPECT_EQ(r.direction, 4);  // brighter above
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.x1, 158);
  EXPECT_EQ(r.y0, 60);
  EXPECT_EQ(r.y1, 60);
}

TEST(VisionEdges, SlantedBoundariesFollowTheirLine) {
  for (double deg : {20.0, 45.0, 70.0, 110.0, 150.0}) {
    double a = deg * kPi / 180, nx = std::sin(a), ny = -std::cos(a);  // the edge line at `deg` from +x (y up)
    auto s = run_edges(stream_of([&](int x, int y) {
      double px = x + 0.5 - 80, py = 60 - (y + 0.5);
      return px * nx + py * ny < 0 ? kGreen : kWhite;
    }));
    const EdgeResult* r = longest(s);
    ASSERT_NE(r, nullptr) << deg;
    // Both end points on the true line (within 2.5 px), far apart.
    for (int end = 0; end < 2; ++end) {
      double ex = (end ? r->x1 : r->x0) + 1.0 - 80, ey = 60 - ((end ? r->y1 : r->y0) + 0.5);
      EXPECT_LT(std::fabs(ex * nx + ey * ny), 2.5) << deg << " end " << end;
    }
    double length = std::hypot(r->x1 - r->x0, r->y1 - r->y0);
    EXPECT_GT(length, 80) << deg;
    // The gradient is normal to the line: brighter (white) on the +n side.
    double gradient_deg = std::atan2(ny, nx) * 180 / kPi;
    double bin_deg = r->direction * 22.5;
    double diff = std::fmod(std::fabs(bin_deg - gradient_deg) + 360, 360);
    EXPECT_LE(std::min(diff, 360 - diff), 22.5 + 1e-9) << deg;
  }
}

TEST(VisionEdges, TheCentreLineOfTheRenderedFieldGivesItsTwoEdges) {
  // From 1 m behind the centre spot at 0.57 m, 20 deg down: the centre line
  // crosses the image at v = 81.8 (camera_test), 5 cm wide (a band of 2-3 rows).
  host::world::CameraScene scene;
  scene.ball[0] = 10;  // out of view
  host::world::CameraNoise noise;
  auto frame = host::world::render(host::world::pinhole_camera(),
                                   host::world::camera_looking(-1.0, 0.0, 0.57, 0.0, 20 * kPi / 180), scene, noise);
  auto s = run_edges(frame.stream);
  int long_horizontal = 0;
  for (int i = 0; i < s.result_count; ++i) {
    const EdgeResult& r = s.results[i];
    if (r.x1 - r.x0 < 100 || std::abs(r.y1 - r.y0) > 3) continue;
    ++long_horizontal;
    EXPECT_NEAR(0.5 * (r.y0 + r.y1), 81.8, 2.5);
  }
  EXPECT_GE(long_horizontal, 2) << "the white band's top and bottom edges";
  EXPECT_LE(s.result_count, vision_fw::kMaxEdgeResults);
}

TEST(VisionEdges, NoiseNeverWritesPastTheStateAndKeeps16) {
  struct Guarded {
    uint8_t before[64];
    vision_fw::EdgeState s;
    uint8_t after[64];
  };
  std::mt19937 rng(5);
  for (int frame = 0; frame < 30; ++frame) {
    Guarded g;
    std::memset(g.before, 0xA5, sizeof g.before);
    std::memset(g.after, 0x5A, sizeof g.after);
    vision_fw::edges_begin_frame(g.s, vision_fw::EdgeSettings{static_cast<uint8_t>(1 + frame % 12), 0});
    std::vector<uint8_t> line(320);
    for (int y = 0; y < 125; ++y) {  // past the frame's 120 lines too
      for (auto& b : line) b = static_cast<uint8_t>(rng() & (frame % 3 == 0 ? 0xFF : 0x0F));
      vision_fw::edges_add_line(g.s, line.data());
      ASSERT_LE(g.s.run_count, vision_fw::kMaxEdgeRuns);
      ASSERT_LE(g.s.result_count, vision_fw::kMaxEdgeResults);
    }
    vision_fw::edges_end_frame(g.s);
    ASSERT_LE(g.s.result_count, vision_fw::kMaxEdgeResults);
    for (uint8_t b : g.before) ASSERT_EQ(b, 0xA5);
    for (uint8_t b : g.after) ASSERT_EQ(b, 0x5A);
    for (int i = 0; i < g.s.result_count; ++i) {
      ASSERT_LT(g.s.results[i].x0, 160);
      ASSERT_LT(g.s.results[i].x1, 160);
      ASSERT_LT(g.s.results[i].y1, 120);
      ASSERT_LT(g.s.results[i].direction, 16);
    }
  }
}

// The pixel parts on the packed lines (vision_fw/host/edge_scan.cpp; the
// AVR's assembly is held to the same by the simavr tests) against the plain
// Roberts cross on the stream's nibbles: eq. 10.3 for every block, and the
// strongest channel's direction at each point.
TEST(VisionEdges, TheScanAndThePointDirectionOnPackedLinesAreTheStreamsRobertsCross) {
  std::mt19937 rng(11);
  std::vector<uint8_t> above(320), line(320);
  uint8_t packed[2][vision_fw::kPackedLineBytes];
  uint8_t points[vision_fw::kEdgePointBytes];
  int marked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int spread = 1 + trial % 16;  // nibbles within +- spread of a base: few and many points
    const int base = static_cast<int>(rng() % 16);
    for (auto* v : {&above, &line})
      for (auto& n : *v) n = static_cast<uint8_t>(std::min(15, std::max(0, base + static_cast<int>(rng() % (2 * spread + 1)) - spread)));
    for (int i = 0; i < 160; ++i) {
      packed[0][i] = static_cast<uint8_t>(above[2 * i] | above[2 * i + 1] << 4);
      packed[1][i] = static_cast<uint8_t>(line[2 * i] | line[2 * i + 1] << 4);
    }
    const uint8_t threshold = static_cast<uint8_t>(1 + trial % 20);
    vision_fw::edge_scan(packed[0], packed[1], threshold, points);
    for (int x = 0; x < 160; ++x) {
      // Pixel x: its Y at stream byte 4p + 1 + 2 (x & 1), its pair's Cb at 4p, Cr at 4p + 2.
      auto y_of = [](const std::vector<uint8_t>& s, int px) { return s[4 * (px / 2) + 1 + 2 * (px & 1)]; };
      auto c_of = [](const std::vector<uint8_t>& s, int px, int c) { return s[4 * (px / 2) + 2 * c]; };
      bool expected = false;
      int best = 0, gx = 0, gy = 0;
      if (x < 159) {
        int m = 0;
        for (int channel = 0; channel < 3; ++channel) {  // Y, Cr, Cb
          auto at = [&](const std::vector<uint8_t>& s, int px) { return channel == 0 ? y_of(s, px) : c_of(s, px, channel == 1 ? 1 : 0); };
          int a = at(above, x), b = at(above, x + 1), c = at(line, x), d = at(line, x + 1);
          int mc = std::abs(a - d) + std::abs(b - c);
          m += mc;
          if (mc > best) best = mc, gx = a - d, gy = b - c;
        }
        expected = m >= threshold;
      }
      ASSERT_EQ((points[x / 8] >> (x % 8)) & 1, expected ? 1 : 0) << "trial " << trial << " x " << x;
      if (!expected) continue;
      ++marked;
      ASSERT_EQ(vision_fw::edge_point_direction(packed[0], packed[1], static_cast<uint8_t>(x)),
                vision_fw::edge_direction(static_cast<int8_t>(gy - gx), static_cast<int8_t>(gx + gy)))
          << "trial " << trial << " x " << x;
    }
  }
  EXPECT_GT(marked, 5000);
}

// The module's frame loop (vision_fw/frames.cpp run_edges_band) on the host
// build's camera: lines are never late there, so one band takes the frame,
// and its segments are the stream's.
TEST(VisionEdges, TheModulesBandOnTheHostCameraIsOneFrameOfTheStreamsSegments) {
  const auto stream = host::vision::busy_field_frame(1).stream;
  host::vision::FrameFeed feed(stream);
  vision_fw::camera::set_feed(&feed);
  auto s = std::make_unique<vision_fw::EdgeState>();
  vision_fw::EdgeBand band = {};
  uint8_t late = 0;
  const vision_fw::EdgeSettings settings = {6, 4};
  EXPECT_TRUE(vision_fw::run_edges_band(*s, band, settings, late, nullptr));
  vision_fw::camera::set_feed(nullptr);
  EXPECT_EQ(band.next, 0) << "the next band starts a frame of segments";
  EXPECT_EQ(late, 0);
  const auto expected = host::vision::stream_edges(stream, settings);
  ASSERT_EQ(s->result_count, expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(s->results[i].x0, expected[i].x0) << i;
    EXPECT_EQ(s->results[i].y1, expected[i].y1) << i;
    EXPECT_EQ(s->results[i].pixels, expected[i].pixels) << i;
  }
}

}  // namespace
