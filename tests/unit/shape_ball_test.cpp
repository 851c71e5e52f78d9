// Ball detection by edge-orientation histograms (thesis 11.2,
// host/shape/ball_*, histogram_integral): the bins, non-maxima
// suppression, the integral image against direct counts (eq. 11.10), the
// overlapped search's memo and depth limit, the outlier tests, and the
// ball found on rendered views with its true centre and radius.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "host/shape/ball_search.hpp"
#include "host/shape/field_view.hpp"

namespace {

using namespace host::shape;
namespace world = host::world;

constexpr double kDeg = 3.14159265358979323846 / 180;

// Grey images as RGB: the same value in each channel.
struct Grey {
  RgbImage im;
  int width, height;
  Grey(int w, int h, uint8_t v) : width(w), height(h) {
    im.width = w, im.height = h;
    im.rgb.assign(3 * static_cast<size_t>(w) * h, v);
  }
  void set(int x, int y, uint8_t v) {
    uint8_t* p = im.pixel(x, y);
    p[0] = p[1] = p[2] = v;
  }
};

Grey flat(int w, int h, uint8_t v) { return Grey(w, h, v); }

void disc(Grey& g, double cx, double cy, double r, uint8_t v) {
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if (std::hypot(x - cx, y - cy) < r) g.set(x, y, v);
}

TEST(ShapeBall, EighteenBinsOfTwentyDegreesOver360) {
  EXPECT_EQ(orientation_bin(100, 0), 0);
  EXPECT_EQ(orientation_bin(100, 37), 1);    // 20.3 deg
  EXPECT_EQ(orientation_bin(0, 100), 4);     // 90 deg
  EXPECT_EQ(orientation_bin(-100, 0), 9);    // 180 deg
  EXPECT_EQ(orientation_bin(0, -100), 13);   // 270 deg
  EXPECT_EQ(orientation_bin(100, -1), 17);   // 359.4 deg
}

TEST(ShapeBall, NonMaximaSuppressionLeavesOnePixelEdges) {
  Grey g = flat(64, 64, 50);
  for (int y = 0; y < 64; ++y)
    for (int x = 30; x < 64; ++x) g.set(x, y, 200);  // a vertical step at x = 29.5
  const OrientationImage e = ball_edges(g.im, BallEdgeOptions{});
  for (int y = 4; y < 60; ++y) {
    int n = 0;
    for (int x = 0; x < 64; ++x)
      if (e.at(x, y) != kNoEdge) {
        ++n;
        EXPECT_NEAR(x, 29.5, 1.0);
        EXPECT_EQ(e.at(x, y), 0);  // gradient along +x
      }
    EXPECT_EQ(n, 1) << "row " << y;
  }
}

TEST(ShapeBall, IntegralHistogramEqualsDirectCounts) {
  std::mt19937 rng(7);
  OrientationImage e;
  e.width = 53, e.height = 41;
  e.bin.resize(static_cast<size_t>(e.width) * e.height);
  for (uint8_t& b : e.bin) b = rng() % 3 == 0 ? static_cast<uint8_t>(rng() % kOrientationBins) : kNoEdge;
  const HistogramIntegral integral(e);
  for (int trial = 0; trial < 200; ++trial) {
    int x0 = static_cast<int>(rng() % 60) - 4, y0 = static_cast<int>(rng() % 48) - 4;
    int x1 = x0 + static_cast<int>(rng() % 40), y1 = y0 + static_cast<int>(rng() % 40);
    Histogram direct{};
    for (int y = std::max(y0, 0); y < std::min(y1, e.height); ++y)
      for (int x = std::max(x0, 0); x < std::min(x1, e.width); ++x)
        if (e.at(x, y) != kNoEdge) ++direct[e.at(x, y)];
    EXPECT_EQ(integral.window(x0, y0, x1, y1), direct) << x0 << "," << y0 << " " << x1 << "," << y1;
  }
}

TEST(ShapeBall, ADiscIsFoundWhereItIsAndASquareIsNot) {
  Grey g = flat(256, 256, 60);
  disc(g, 171.3, 90.6, 14, 190);
  // A square has four orientations only: every window over it has zero bins.
  for (int y = 180; y < 220; ++y)
    for (int x = 40; x < 80; ++x) g.set(x, y, 190);
  const BallResult r = detect_balls(g.im, BallOptions{});
  ASSERT_EQ(r.candidates.size(), 1u);
  const BallCandidate& c = r.candidates[0];
  EXPECT_NEAR(c.centre_x, 171.3, 1.5);
  EXPECT_NEAR(c.centre_y, 90.6, 1.5);
  EXPECT_NEAR(c.radius, 14, 2.5);
  // The window holds the whole disc and is at most twice its size (11.12's reasoning).
  EXPECT_LE(c.x, 171.3 - 14);
  EXPECT_GE(c.x + c.size, 171.3 + 14);
  EXPECT_LT(c.size, 4 * 28);  // windows at half-side steps: the smallest holding a disc of D is under 4 D
  EXPECT_GT(r.calls, 9);
  EXPECT_LE(r.windows_evaluated, r.calls);
}

TEST(ShapeBall, MemoTableAnswersRepeatedWindowsAndTheDepthLimitHolds) {
  Grey g = flat(256, 256, 60);
  disc(g, 100, 100, 6, 200);
  BallOptions o;
  o.outlier_tests = false;
  const BallResult deep = detect_balls(g.im, o);
  // Siblings of neighbouring parents coincide: some calls are answered by the memo.
  EXPECT_LT(deep.windows_evaluated, deep.calls);
  for (const BallCandidate& c : deep.candidates) EXPECT_LE(c.level, o.max_level);
  o.max_level = 2;
  const BallResult shallow = detect_balls(g.im, o);
  ASSERT_FALSE(shallow.candidates.empty());
  for (const BallCandidate& c : shallow.candidates) EXPECT_LE(c.level, 2);
  EXPECT_LT(shallow.calls, deep.calls);
}

TEST(ShapeBall, OutlierTestsRejectWhatIsNotRound) {
  // Eq. 11.12's lower bound: a disc of 12 px in windows held at 128 px has
  // far fewer edge pixels than a ball filling half the window would.
  Grey g = flat(256, 256, 60);
  disc(g, 100, 100, 6, 200);
  BallOptions o;
  o.min_window = 128;
  EXPECT_TRUE(detect_balls(g.im, o).candidates.empty());
  o.outlier_tests = false;
  EXPECT_FALSE(detect_balls(g.im, o).candidates.empty());
  o.outlier_tests = true;
  o.min_window = 24;
  EXPECT_EQ(detect_balls(g.im, o).candidates.size(), 1u);
  // Eq. 11.11: a histogram with one dominant direction is not uniform.
  Grey half = flat(256, 256, 60);
  disc(half, 128, 128, 20, 200);
  for (int y = 100; y < 156; ++y)
    for (int x = 128; x < 132; ++x) half.set(x, y, 200);  // a bar across the disc's right half
  BallOptions strict;
  strict.alpha = 0.05;
  EXPECT_TRUE(detect_balls(half.im, strict).candidates.empty());
}

TEST(ShapeBall, RadialTestRejectsAClusterOfSmallBlobs) {
  // 3x3 blobs of 5 px radius: a window over them has every orientation, a
  // uniform histogram and an edge count 11.12 accepts, but the cluster's
  // outline is not one circle.
  Grey g = flat(256, 256, 60);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) disc(g, 110 + 13 * i, 100 + 13 * j, 5, 200);
  BallOptions o;
  o.min_window = 64;  // no window small enough for one blob alone
  o.min_radial = 0;
  const BallResult loose = detect_balls(g.im, o);
  ASSERT_FALSE(loose.candidates.empty());
  EXPECT_LT(loose.candidates[0].radial, 0.55);
  o.min_radial = 0.55;
  const BallResult strict = detect_balls(g.im, o);
  for (const BallCandidate& c : strict.candidates)
    ADD_FAILURE() << c.x << "," << c.y << " " << c.size << " radial " << c.radial << " r " << c.radius << " n " << c.edge_pixels;
  // A disc's outline is radial.
  Grey d = flat(256, 256, 60);
  disc(d, 120, 110, 15, 200);
  const BallResult one = detect_balls(d.im, o);
  ASSERT_EQ(one.candidates.size(), 1u);
  EXPECT_GT(one.candidates[0].radial, 0.9);
}

struct BallView {
  world::CameraIntrinsics k = vga_pinhole();
  world::CameraPose pose;
  world::CameraScene scene;
};

TEST(ShapeBall, FindsTheRenderedBallWithItsTrueCentreAndRadius) {
  int found = 0, false_positives = 0, views = 0;
  // Balls of 14 to 22 px radius (a smaller one, 10 px at 1.6 m, leaves bins empty: docs/shape_vision.md).
  for (double ahead : {0.6, 1.0}) {
    for (double side : {-0.25, 0.3}) {
      BallView v;
      v.pose = world::camera_looking(0.8, -0.6, 0.57, 10 * kDeg, 25 * kDeg);
      v.scene.ball[0] = 0.8 + ahead, v.scene.ball[1] = -0.6 + side;
      Point2 truth;
      double radius;
      ASSERT_TRUE(ball_in_image(v.k, v.pose, v.scene, truth, radius));
      const RgbImage image = render_view(v.k, v.pose, v.scene, ViewNoise{static_cast<uint32_t>(views + 3)});
      const BallResult r = detect_balls(image, BallOptions{});
      ++views;
      bool hit = false;
      for (const BallCandidate& c : r.candidates) {
        if (std::hypot(c.centre_x - truth.x, c.centre_y - truth.y) < 3 && std::fabs(c.radius - radius) < 0.25 * radius)
          hit = true;
        else
          ++false_positives;
      }
      found += hit;
      EXPECT_TRUE(hit) << "ball at " << truth.x << ", " << truth.y << " r " << radius;
      if (!hit)
        for (const BallCandidate& c : r.candidates)
          std::printf("  candidate %.1f %.1f r %.1f window %d %d %d\n", c.centre_x, c.centre_y, c.radius, c.x, c.y, c.size);
      EXPECT_GT(r.calls, 0);
    }
  }
  EXPECT_EQ(found, views);
  EXPECT_LE(false_positives, 1) << "over " << views << " views";
}

}  // namespace
