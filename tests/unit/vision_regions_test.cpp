// vision_fw's on-line region growing (thesis 10.2.1) on synthetic scenes
// with known ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <vector>

#include "support/vision_scene.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/vision.hpp"

namespace {

using namespace vision_fw;
using vision_scene::count_pixels;
using vision_scene::results_of;
using vision_scene::run_regions;

// The pixel set's own centroid, to compare the rounded one with.
template <class Scene>
void true_centroid(const Scene& scene, uint8_t object, double& cx, double& cy) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < kImageHeight; ++y)
    for (int x = 0; x < kImageWidth; ++x)
      if (scene(x, y) == object) sx += x, sy += y, n += 1;
  cx = sx / n;
  cy = sy / n;
}

TEST(VisionRegions, OrangeDiscCentroidAndPixelCount) {
  const double kCx = 70.3, kCy = 50.6, kRadius = 12;
  auto scene = [&](int x, int y) {
    return (x - kCx) * (x - kCx) + (y - kCy) * (y - kCy) <= kRadius * kRadius ? kOrange : kGreen;
  };
  RegionState s = run_regions(scene);
  auto balls = results_of(s, kOrange);
  ASSERT_EQ(balls.size(), 1u);
  const RegionResult& ball = balls[0];
  // Exact: every orange pixel counted once.
  EXPECT_EQ(ball.pixels, count_pixels(scene, kOrange));
  // The disc's area pi r^2 = 452.4 within 3 %.
  EXPECT_NEAR(ball.pixels, 3.14159265 * kRadius * kRadius, 0.03 * 3.14159265 * kRadius * kRadius);
  // Centroid: the pixel set's rounded to the pixel, the disc's centre within 1 px.
  double cx, cy;
  true_centroid(scene, kOrange, cx, cy);
  EXPECT_NEAR(ball.centroid_x, cx, 0.5 + 1e-9);
  EXPECT_NEAR(ball.centroid_y, cy, 0.5 + 1e-9);
  EXPECT_NEAR(ball.centroid_x, kCx, 1.0);
  EXPECT_NEAR(ball.centroid_y, kCy, 1.0);
  EXPECT_EQ(ball.x_min, 59);
  EXPECT_EQ(ball.x_max, 82);
  EXPECT_EQ(ball.y_min, 39);
  EXPECT_EQ(ball.y_max, 62);
  // The field around it is one region with every other pixel.
  auto field = results_of(s, kGreen);
  ASSERT_EQ(field.size(), 1u);
  EXPECT_EQ(field[0].pixels + ball.pixels, kImageWidth * kImageHeight);
  EXPECT_EQ(field[0].x_min, 0);
  EXPECT_EQ(field[0].x_max, kImageWidth - 1);
  EXPECT_EQ(field[0].y_max, kImageHeight - 1);
  EXPECT_EQ(s.dropped_runs, 0);
  EXPECT_EQ(s.dropped_regions, 0);
}

TEST(VisionRegions, UShapeMergesIntoOneRegion) {
  // Two arms grow as two regions from the top; the bottom bar joins them.
  auto scene = [](int x, int y) {
    bool arm = ((x >= 30 && x <= 39) || (x >= 60 && x <= 69)) && y >= 20 && y <= 79;
    bool bottom = x >= 30 && x <= 69 && y >= 80 && y <= 89;
    return arm || bottom ? kYellow : kUnknown;
  };
  RegionState s = run_regions(scene);
  ASSERT_EQ(s.result_count, 1);
  const RegionResult& u = s.results[0];
  EXPECT_EQ(u.object, kYellow);
  EXPECT_EQ(u.pixels, 2 * 10 * 60 + 40 * 10);
  EXPECT_EQ(u.x_min, 30);
  EXPECT_EQ(u.x_max, 69);
  EXPECT_EQ(u.y_min, 20);
  EXPECT_EQ(u.y_max, 89);
  double cx, cy;
  true_centroid(scene, kYellow, cx, cy);
  EXPECT_NEAR(u.centroid_x, cx, 0.5 + 1e-9);
  EXPECT_NEAR(u.centroid_y, cy, 0.5 + 1e-9);
}

TEST(VisionRegions, CombMergesFiveRegionsInOneRun) {
  // Five teeth, five regions, joined by one run of the base: a chain of
  // logical merges in one line, one physical merge after it.
  auto scene = [](int x, int y) {
    bool tooth = x >= 10 && x <= 94 && (x - 10) % 20 < 5 && y >= 10 && y <= 59;
    bool base = x >= 10 && x <= 94 && y >= 60 && y <= 69;
    return tooth || base ? kBlue : kUnknown;
  };
  RegionState s = run_regions(scene);
  ASSERT_EQ(s.result_count, 1);
  EXPECT_EQ(s.results[0].pixels, count_pixels(scene, kBlue));
  EXPECT_EQ(s.results[0].pixels, 5 * 5 * 50 + 85 * 10);
  EXPECT_EQ(s.results[0].x_min, 10);
  EXPECT_EQ(s.results[0].x_max, 94);
  // An m: one region splitting downward needs no merge and stays one.
  auto m = [](int x, int y) {
    bool top = x >= 20 && x <= 79 && y >= 10 && y <= 19;
    bool leg = ((x >= 20 && x <= 29) || (x >= 45 && x <= 54) || (x >= 70 && x <= 79)) && y >= 20 && y <= 69;
    return top || leg ? kWhite : kUnknown;
  };
  RegionState sm = run_regions(m);
  ASSERT_EQ(sm.result_count, 1);
  EXPECT_EQ(sm.results[0].pixels, 60 * 10 + 3 * 10 * 50);
}

TEST(VisionRegions, GoalSplitByKeeperGivesTwoRegions) {
  // A yellow goal, a black keeper taller than it in front of its middle.
  auto scene = [](int x, int y) {
    if (x >= 75 && x <= 84 && y >= 25 && y <= 69) return kBlack;
    if (x >= 40 && x <= 119 && y >= 30 && y <= 59) return kYellow;
    return kGreen;
  };
  RegionState s = run_regions(scene);
  auto goal = results_of(s, kYellow);
  ASSERT_EQ(goal.size(), 2u);
  std::sort(goal.begin(), goal.end(), [](const RegionResult& a, const RegionResult& b) { return a.x_min < b.x_min; });
  EXPECT_EQ(goal[0].pixels, 35 * 30);
  EXPECT_EQ(goal[0].x_min, 40);
  EXPECT_EQ(goal[0].x_max, 74);
  EXPECT_EQ(goal[0].centroid_x, 57);  // (40 + 74) / 2
  EXPECT_EQ(goal[1].pixels, 35 * 30);
  EXPECT_EQ(goal[1].x_min, 85);
  EXPECT_EQ(goal[1].x_max, 119);
  EXPECT_EQ(goal[1].centroid_x, 102);
  EXPECT_EQ(goal[0].centroid_y, 45);  // (30 + 59) / 2 = 44.5, rounded up
  auto keeper = results_of(s, kBlack);
  ASSERT_EQ(keeper.size(), 1u);
  EXPECT_EQ(keeper[0].pixels, 10 * 45);
  EXPECT_EQ(results_of(s, kGreen).size(), 1u);
}

TEST(VisionRegions, DiagonalNeighboursAreSeparate) {
  // Runs connect when they overlap (4-connectivity): a diagonal of single
  // pixels is ten regions.
  auto scene = [](int x, int y) { return x == y + 20 && y < 10 ? kCyan : kUnknown; };
  RegionState s = run_regions(scene);
  ASSERT_EQ(s.result_count, 10);
  for (int i = 0; i < s.result_count; ++i) EXPECT_EQ(s.results[i].pixels, 1);
}

// 30 rectangles with distinct areas, six to a band of 24 lines.
int blob_width(int k) { return 1 + k % 15; }
int blob_height(int k) { return k < 15 ? 9 : 20; }
uint8_t blob_scene(int x, int y) {
  int column = x / 26, band = y / 24;
  int k = band * 6 + column;
  if (column >= 6 || k >= 30) return kUnknown;
  int dx = x - column * 26, dy = y - band * 24;
  return dx < blob_width(k) && dy < blob_height(k) ? kMagenta : kUnknown;
}

TEST(VisionRegions, MoreThanSixteenBlobsKeepTheSixteenLargest) {
  std::vector<int> areas;
  for (int k = 0; k < 30; ++k) areas.push_back(blob_width(k) * blob_height(k));
  std::sort(areas.rbegin(), areas.rend());
  ASSERT_EQ(std::set<int>(areas.begin(), areas.end()).size(), 30u) << "areas distinct";
  RegionState s = run_regions(blob_scene);
  ASSERT_EQ(s.result_count, kMaxResults);
  std::vector<int> kept;
  for (int i = 0; i < s.result_count; ++i) kept.push_back(s.results[i].pixels);
  std::sort(kept.rbegin(), kept.rend());
  EXPECT_EQ(kept, std::vector<int>(areas.begin(), areas.begin() + kMaxResults));
  EXPECT_EQ(s.dropped_regions, 0);

  // With a noise threshold only regions of at least min_pixels are reported.
  RegionState t = run_regions(blob_scene, 200);
  std::vector<int> big;
  for (int a : areas)
    if (a >= 200) big.push_back(a);
  ASSERT_EQ(t.result_count, big.size());
  for (int i = 0; i < t.result_count; ++i) EXPECT_GE(t.results[i].pixels, 200);
}

// The state between guard bytes: a write past any of its buffers that
// leaves the struct shows in them (ASan sees the rest).
struct Guarded {
  uint8_t before[64];
  RegionState s;
  uint8_t after[64];
};

void expect_consistent(const RegionState& s) {
  ASSERT_LE(s.free_count, kMaxRegions);
  ASSERT_LE(s.result_count, kMaxResults);
  ASSERT_LE(s.run_count[0], kMaxRunsPerLine);
  ASSERT_LE(s.run_count[1], kMaxRunsPerLine);
  std::set<int> free_ones;
  int listed = 0;
  for (uint8_t i = s.free_head; i != kNoRegion && listed <= kMaxRegions; i = s.regions[i].father, ++listed) {
    ASSERT_LT(i, kMaxRegions);
    ASSERT_FALSE(s.regions[i].flags & kRegionInUse) << "a free region in use";
    free_ones.insert(i);
  }
  ASSERT_EQ(listed, s.free_count) << "the free list and its count disagree";
  ASSERT_EQ(free_ones.size(), s.free_count) << "a region twice in the FILO";
  int in_use = 0;
  for (const Region& r : s.regions) in_use += (r.flags & kRegionInUse) != 0;
  ASSERT_EQ(in_use + s.free_count, kMaxRegions) << "a region lost";
  const int previous = s.previous;
  for (int i = 0; i < s.run_count[previous]; ++i) {
    const Run& run = s.runs[previous][i];
    ASSERT_GE(run.length, 1);
    ASSERT_LE(run.start + run.length, kImageWidth);
    if (run.region == kNoRegion) continue;
    ASSERT_LT(run.region, kMaxRegions);
    ASSERT_TRUE(s.regions[run.region].flags & kRegionInUse);
    ASSERT_EQ(s.regions[run.region].father, run.region) << "runs point at roots after the line";
  }
  for (int i = 0; i < s.result_count; ++i) {
    const RegionResult& r = s.results[i];
    ASSERT_GE(r.pixels, 1);
    ASSERT_LE(r.x_min, r.centroid_x);
    ASSERT_LE(r.centroid_x, r.x_max);
    ASSERT_LE(r.y_min, r.centroid_y);
    ASSERT_LE(r.centroid_y, r.y_max);
    ASSERT_LT(r.x_max, kImageWidth);
    ASSERT_LT(r.y_max, kImageHeight);
  }
}

TEST(VisionRegions, RandomNoiseLinesNeverOverflowAnything) {
  std::mt19937 random(4);
  Guarded g;
  std::memset(&g, 0xA5, sizeof g);
  uint8_t line[kImageWidth];
  int frames_with_drops = 0;
  for (int frame = 0; frame < 200; ++frame) {
    regions_begin_frame(g.s, RegionSettings{static_cast<uint16_t>(frame % 3)});
    int kind = frame % 4;  // pixel noise, full-byte noise, short runs, long runs
    for (int y = 0; y < kImageHeight + 8; ++y) {  // lines past the frame are ignored
      for (int x = 0; x < kImageWidth;) {
        int length = kind == 2 ? 1 + random() % 4 : kind == 3 ? 1 + random() % 30 : 1;
        uint8_t object = static_cast<uint8_t>(kind == 1 ? random() % 256 : random() % 4);
        for (int i = 0; i < length && x < kImageWidth; ++i) line[x++] = object;
      }
      regions_add_line(g.s, line);
      expect_consistent(g.s);
      if (HasFatalFailure()) return;
    }
    EXPECT_EQ(g.s.line, kImageHeight);
    regions_end_frame(g.s);
    expect_consistent(g.s);
    if (HasFatalFailure()) return;
    EXPECT_EQ(g.s.free_count, kMaxRegions) << "every region back in the FILO";
    frames_with_drops += g.s.dropped_runs > 0 || g.s.dropped_regions > 0;
  }
  for (uint8_t b : g.before) ASSERT_EQ(b, 0xA5);
  for (uint8_t b : g.after) ASSERT_EQ(b, 0xA5);
  EXPECT_GT(frames_with_drops, 100) << "the noise did fill the buffers";
}

TEST(VisionRegions, TooManyRunsAndRegionsAreDroppedAndCounted) {
  // 40 stripes a line: 20 runs kept, each with its region.
  static_assert(kMaxRunsPerLine == kMaxRegions, "the stripes fill both buffers at once");
  auto scene = [](int x, int) { return x % 4 < 2 ? kOrange : kUnknown; };
  RegionState s = run_regions(scene);
  ASSERT_EQ(s.result_count, kMaxResults);
  for (int i = 0; i < s.result_count; ++i) {
    EXPECT_EQ(s.results[i].pixels, 2 * kImageHeight);
    EXPECT_LT(s.results[i].x_max, 4 * kMaxRunsPerLine);  // the first 20 stripes
  }
  EXPECT_EQ(s.dropped_runs, 255);  // 20 a line, saturated
  EXPECT_EQ(s.dropped_regions, 0);
  EXPECT_EQ(s.free_count, kMaxRegions);
  // The stripes shifted by two pixels every other line: no run touches the
  // line before's, whose 20 regions are only finished after the line, so
  // every other line finds none free.
  auto shifted = [](int x, int y) { return (x + 2 * (y % 2)) % 4 < 2 ? kOrange : kUnknown; };
  RegionState t = run_regions(shifted);
  EXPECT_EQ(t.dropped_regions, 255);
  ASSERT_EQ(t.result_count, kMaxResults);
  for (int i = 0; i < t.result_count; ++i) EXPECT_EQ(t.results[i].pixels, 2);
  EXPECT_EQ(t.free_count, kMaxRegions);
}

}  // namespace

namespace {

TEST(VisionRegions, FirmwareTestPatternHasFieldLineAndBall) {
  // The pattern vision_fw runs on the chip until it has a camera: field,
  // a white line over lines 40..42, a ball of radius 10 at (100, 80).
  auto scene = [](int x, int y) {
    return vision_fw::test_pattern_class(static_cast<uint8_t>(x), static_cast<uint8_t>(y));
  };
  vision_fw::RegionState s = run_regions(scene, 4);
  auto balls = results_of(s, kOrange);
  ASSERT_EQ(balls.size(), 1u);
  EXPECT_EQ(balls[0].centroid_x, 100);
  EXPECT_EQ(balls[0].centroid_y, 80);
  EXPECT_NEAR(balls[0].pixels, 3.14159265 * 100, 0.06 * 3.14159265 * 100);
  auto line = results_of(s, kWhite);
  ASSERT_EQ(line.size(), 1u);
  EXPECT_EQ(line[0].pixels, 3 * kImageWidth);
  EXPECT_EQ(line[0].y_min, 40);
  EXPECT_EQ(results_of(s, kGreen).size(), 2u);  // above and below the line
}

}  // namespace

namespace {

TEST(VisionRegions, RunsOfALineAreItsPlainRunLengthCode) {
  // The AVR-shaped encoder (pointer walk, down counter) against the plain
  // definition: the first kMaxRunsPerLine runs of known classes, start and length.
  std::mt19937 random(5);
  for (int trial = 0; trial < 300; ++trial) {
    uint8_t line[kImageWidth];
    for (int x = 0; x < kImageWidth;) {
      int length = 1 + random() % (trial % 3 == 0 ? 2 : trial % 3 == 1 ? 9 : 60);
      uint8_t object = static_cast<uint8_t>(random() % 5);
      for (int i = 0; i < length && x < kImageWidth; ++i) line[x++] = object;
    }
    if (trial == 0) std::memset(line, kGreen, sizeof line);  // one run, the whole line
    if (trial == 1) line[kImageWidth - 1] = kOrange;         // a last run of one pixel
    std::vector<vision_fw::Run> expected;
    int dropped = 0;
    for (int x = 0; x < kImageWidth;) {
      int start = x;
      while (x < kImageWidth && line[x] == line[start]) ++x;
      if (line[start] == kUnknown) continue;
      if (expected.size() == kMaxRunsPerLine) {
        ++dropped;
        continue;
      }
      expected.push_back(vision_fw::Run{static_cast<uint8_t>(start), static_cast<uint8_t>(x - start), line[start], 0});
    }
    RegionState s;
    regions_begin_frame(s, RegionSettings{0});
    regions_add_line(s, line);
    ASSERT_EQ(s.run_count[s.previous], expected.size()) << trial;
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(s.runs[s.previous][i].start, expected[i].start) << trial << " run " << i;
      EXPECT_EQ(s.runs[s.previous][i].length, expected[i].length) << trial << " run " << i;
      EXPECT_EQ(s.runs[s.previous][i].object, expected[i].object) << trial << " run " << i;
    }
    EXPECT_EQ(s.dropped_runs, dropped);
  }
}

}  // namespace
