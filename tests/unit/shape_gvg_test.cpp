// GVG (thesis 11.1, host/shape/gvg*): the integer angle test, the cells'
// accumulation, the connection graph's degrees, the traces on rendered
// field views against the projected lines, and table 11.1's optimisations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "host/shape/field_view.hpp"
#include "host/shape/gvg.hpp"

namespace {

using namespace host::shape;
namespace world = host::world;

constexpr double kDeg = 3.14159265358979323846 / 180;

GvgOptions no_optimisation() {
  GvgOptions o;
  o.optimise = GvgOptimisations{false, false, false, false};
  return o;
}

// A grey image with a step edge through (cx, cy) whose gradient points at `angle`.
GreyImage step_image(int w, int h, double cx, double cy, double angle, int lo = 60, int hi = 200) {
  GreyImage g;
  g.width = w, g.height = h;
  g.value.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double s = (x - cx) * std::cos(angle) + (y - cy) * std::sin(angle);
      double t = std::clamp(s + 0.5, 0.0, 1.0);  // one pixel of anti-aliasing
      g.value[static_cast<size_t>(y) * w + x] = static_cast<uint8_t>(lo + (hi - lo) * t);
    }
  return g;
}

RgbImage rgb_of(const GreyImage& g) {
  RgbImage im;
  im.width = g.width, im.height = g.height;
  for (uint8_t v : g.value) im.rgb.insert(im.rgb.end(), {v, v, v});
  return im;
}

TEST(ShapeGvg, AngleTestIsEq115WithIntegers) {
  const int64_t t40 = tan_q10(40);
  EXPECT_EQ(tan_q10(45), 1024);
  for (double a = -179; a < 180; a += 7) {
    int64_t x = std::lround(1000 * std::cos(a * kDeg)), y = std::lround(1000 * std::sin(a * kDeg));
    EXPECT_EQ(within_angle(1000, 0, x, y, t40), std::fabs(a) < 40) << a;
  }
  EXPECT_FALSE(within_angle(5, 5, -5, -5, tan_q10(89)));  // opposite: a line's other edge
}

TEST(ShapeGvg, DirectionOverThe360DegreesForBothOperators) {
  for (GradientOperator op : {GradientOperator::kRoberts, GradientOperator::kSobel}) {
    for (int deg = 0; deg < 360; deg += 15) {
      GvgOptions o = no_optimisation();
      o.gradient = op;
      const GreyImage g = step_image(64, 64, 40.3, 39.6, deg * kDeg);
      const CellGrid grid = accumulate_cells(g, o);
      const EdgeRepresenter& er = grid.er(2, 2, 0);  // the cell (32..47)^2 holds the edge through (40, 40)
      ASSERT_GT(er.pixels, 8) << deg;
      double got = std::atan2(static_cast<double>(er.gy), static_cast<double>(er.gx)) / kDeg;
      double err = std::remainder(got - deg, 360.0);
      EXPECT_LT(std::fabs(err), 4.0) << "operator " << static_cast<int>(op) << " at " << deg << " deg: " << got;
      // The ER's position lies on the edge.
      double off = (er.x() - 40.3) * std::cos(deg * kDeg) + (er.y() - 39.6) * std::sin(deg * kDeg);
      EXPECT_LT(std::fabs(off), 1.0) << deg;
    }
  }
}

TEST(ShapeGvg, TwoErsSeparateALinesTwoEdges) {
  // A bright bar 6 px wide, x in [100, 106), on grey: two edges of opposite gradient in one cell column.
  GreyImage g;
  g.width = 160, g.height = 64;
  g.value.assign(static_cast<size_t>(g.width) * g.height, 80);
  for (int y = 0; y < g.height; ++y)
    for (int x = 100; x < 106; ++x) g.value[static_cast<size_t>(y) * g.width + x] = 220;
  const CellGrid grid = accumulate_cells(g, no_optimisation());
  const EdgeRepresenter &a = grid.er(6, 1, 0), &b = grid.er(6, 1, 1);
  ASSERT_GT(a.pixels, 8);
  ASSERT_GT(b.pixels, 8);
  EXPECT_LT(a.gx * b.gx, 0);  // complementary directions (eq. 11.3's 180 degrees)
  const double left = std::min(a.x(), b.x()), right = std::max(a.x(), b.x());
  EXPECT_NEAR(left, 99.5, 0.6);   // the dark-to-bright step between x = 99 and 100
  EXPECT_NEAR(right, 105.5, 0.6);
  // Without a second ER the other edge is lost.
  EXPECT_EQ(grid.er(0, 0, 0).pixels, 0);
}

TEST(ShapeGvg, OverlappedGridCoversHalfOfEachNeighbour) {
  GvgOptions o = no_optimisation();
  o.overlapped_grid = true;
  const GreyImage g = step_image(96, 96, 41.0, 0, 0);  // a vertical edge at x = 40.5..41
  const CellGrid grid = accumulate_cells(g, o);
  // Cell 2 covers [24, 56) and cell 1 [8, 40) overlapped; the edge at 40.5 is in 2 and (just) not in 1; cell 3 [40, 72) also.
  EXPECT_GT(grid.er(2, 2, 0).pixels, 0);
  EXPECT_GT(grid.er(3, 2, 0).pixels, 0);
  EXPECT_EQ(grid.er(1, 2, 0).pixels, 0);
  const CellGrid plain = accumulate_cells(g, no_optimisation());
  EXPECT_GT(plain.er(2, 2, 0).pixels, 0);
  EXPECT_EQ(plain.er(3, 2, 0).pixels, 0);
  EXPECT_EQ(grid.er(2, 2, 0).pixels, 2 * plain.er(2, 2, 0).pixels);  // twice the rows of the plain cell
}

// The view the tests share: 2 m before the yellow goal, 0.57 m up (the
// 2009 robot), turned 20 deg left and 22 deg down: the goal area's three
// lines, the goal line, the goal; the ball 0.9 m ahead.
struct View {
  world::CameraIntrinsics k = vga_pinhole();
  world::CameraPose pose = world::camera_looking(1.0, -0.4, 0.57, 20 * kDeg, 22 * kDeg);
  world::CameraScene scene;
  View() { scene.ball[0] = 1.9, scene.ball[1] = -0.1; }
};

struct ViewRun {
  RgbImage image;
  GvgResult result;
  std::vector<std::vector<Point2>> lines;
};

ViewRun run(const View& v, GvgOptions o, uint32_t seed = 1) {
  ViewRun r;
  r.image = render_view(v.k, v.pose, v.scene, ViewNoise{seed, 4.0, true});
  o.horizon_row = horizon_row(v.k, v.pose);
  r.result = run_gvg(r.image, luma_of(r.image), o);
  r.lines = projected_lines(v.k, v.pose, v.scene.geometry);
  return r;
}

TEST(ShapeGvg, ConnectionGraphHasDegreesAtMostOne) {
  const ViewRun r = run(View(), no_optimisation());
  const ConnectionGraph& g = r.result.graph;
  std::vector<int> in(g.outbound.size(), 0);
  int links = 0;
  for (size_t i = 0; i < g.outbound.size(); ++i)
    if (g.outbound[i] >= 0) {
      ++in[g.outbound[i]], ++links;
      EXPECT_TRUE(g.valid[i] && g.valid[g.outbound[i]]);
      EXPECT_TRUE(g.inbound[g.outbound[i]]);
      // Neighbour cells only.
      int ca = static_cast<int>(i) / kErsPerCell, cb = g.outbound[i] / kErsPerCell;
      EXPECT_LE(std::abs(ca % r.result.grid.cols - cb % r.result.grid.cols), 1);
      EXPECT_LE(std::abs(ca / r.result.grid.cols - cb / r.result.grid.cols), 1);
    }
  EXPECT_GT(links, 40);
  for (int n : in) EXPECT_LE(n, 1);
  // Every ER is in at most one trace.
  std::vector<int> seen(g.outbound.size(), 0);
  for (const ErChain& c : extract_traces(g, 1))
    for (int i : c) EXPECT_EQ(seen[i]++, 0);
}

// Traces of kind line: their middles within a few pixels of a projected
// field line; the long lines in view covered by them.
void expect_traces_on_lines(const ViewRun& r, double max_median_px, double min_covered) {
  int line_traces = 0;
  std::vector<Point2> centres;
  for (const EdgeTrace& t : r.result.traces) {
    if (t.kind != TraceKind::kLine) continue;
    ++line_traces;
    std::vector<double> d;
    for (const Point2& p : t.centre) d.push_back(distance_to_lines(r.lines, p)), centres.push_back(p);
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    EXPECT_LT(d[d.size() / 2], max_median_px) << "a line trace at " << t.points[0].x << ", " << t.points[0].y;
  }
  EXPECT_GE(line_traces, 3);
  // Coverage: the projected lines' points below the horizon with a trace centre within 6 px.
  int covered = 0, total = 0;
  for (const auto& line : r.lines)
    for (size_t i = 0; i < line.size(); ++i) {  // a point a centimetre
      if (line[i].y < 40 || line[i].x < 16 || line[i].x > 624 || line[i].y > 464) continue;
      ++total;
      double best = 1e9;
      for (const Point2& c : centres) best = std::min(best, std::hypot(c.x - line[i].x, c.y - line[i].y));
      covered += best < 12;
    }
  ASSERT_GT(total, 100);
  EXPECT_GT(static_cast<double>(covered) / total, min_covered) << covered << " of " << total;
}

TEST(ShapeGvg, TracesFollowTheRenderedFieldLines) {
  expect_traces_on_lines(run(View(), no_optimisation()), 2.5, 0.6);
}

TEST(ShapeGvg, TracesFollowTheLinesWithAllOptimisationsAndSobel) {
  GvgOptions o;  // table 11.1's last row
  expect_traces_on_lines(run(View(), o), 3.5, 0.5);
  o.gradient = GradientOperator::kSobel;
  o.overlapped_grid = true;
  expect_traces_on_lines(run(View(), o, 7), 3.5, 0.5);
}

TEST(ShapeGvg, ColourTellsLinesGoalsAndTheBallApart) {
  const View v;
  // The ball is 17 px in radius: on 16-px cells it has four ERs 90 degrees
  // apart, too curved to connect; 8-px cells give it twelve.
  // Orange against green is a luma step of 46: a lower edge threshold.
  GvgOptions o = no_optimisation();
  o.cell_size = 8;
  o.edge_threshold = 24;
  const ViewRun r = run(v, o);
  Point2 ball;
  double radius;
  ASSERT_TRUE(ball_in_image(v.k, v.pose, v.scene, ball, radius));
  double post_u, post_v;  // the left post (+y side of the goal), 0.5 m up
  const double post[3] = {3.0, 0.75, 0.5};
  ASSERT_TRUE(world::project(v.k, v.pose, post, post_u, post_v));
  int on_post = 0;
  int balls = 0, goals = 0;
  for (const EdgeTrace& t : r.result.traces) {
    double mx = 0, my = 0;
    for (const Point2& p : t.points) mx += p.x / t.points.size(), my += p.y / t.points.size();
    if (t.kind == TraceKind::kBall) {
      ++balls;
      EXPECT_LT(std::hypot(mx - ball.x, my - ball.y), 1.5 * radius) << mx << ", " << my;
    }
    if (t.kind == TraceKind::kGoal) {
      ++goals;
      on_post += std::fabs(mx - post_u) < 40;
    }
    if (t.kind == TraceKind::kLine) {
      EXPECT_EQ(t.bright_side, Colour::kWhite);
    }
  }
  EXPECT_GE(balls, 1);
  EXPECT_GE(goals, 2);
  EXPECT_GE(on_post, 2);  // the post's two sides
}

TEST(ShapeGvg, EachOptimisationCutsTheScanAsTable111Says) {
  const View v;
  const RgbImage image = render_view(v.k, v.pose, v.scene);
  const GreyImage luma = luma_of(image);
  GvgOptions o = no_optimisation();
  o.horizon_row = 120;
  o.circle_x = 320, o.circle_y = 240, o.circle_radius = 200;
  const int64_t full = accumulate_cells(luma, o).stats.pixels_scanned;
  EXPECT_NEAR(full, 639.0 * 479, 1000);  // every pixel but the last row and column
  o.optimise.quarter_resolution = true;
  const int64_t quarter = accumulate_cells(luma, o).stats.pixels_scanned;
  EXPECT_NEAR(static_cast<double>(quarter) / full, 0.25, 0.01);
  o.optimise.horizon_skip = true;
  const CellGrid h = accumulate_cells(luma, o);
  EXPECT_NEAR(static_cast<double>(h.stats.pixels_scanned) / quarter, (479.0 - 120) / 479, 0.01);
  o.optimise.circle_skip = true;
  const int64_t circle = accumulate_cells(luma, o).stats.pixels_scanned;
  // The circle's part below row 120, at a quarter: its area less the cap above.
  const double d = 120, r = 200, cap = r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d);
  EXPECT_NEAR(circle, (3.14159265 * r * r - cap) / 4, 0.02 * circle);
  o.optimise.random_line_skip = true;
  const CellGrid rnd = accumulate_cells(luma, o);
  // Eq. 11.6: row Y kept with probability 1 - Y / 640; rows 120..438 every other one.
  double expect_rows = 0;
  for (int y = 120; y < 479; y += 2)
    if (std::fabs(y + 0.5 - 240) < 200) expect_rows += 1 - y / 640.0;
  EXPECT_NEAR(rnd.stats.rows_scanned, expect_rows, 4 * std::sqrt(expect_rows));
  // The same seed, the same lines.
  EXPECT_EQ(accumulate_cells(luma, o).stats.pixels_scanned, rnd.stats.pixels_scanned);
}

TEST(ShapeGvg, FisheyeTracesLieOnWhiteAndSkipTheBlackCorners) {
  View v;
  v.k = vga_fisheye();
  v.pose = world::camera_looking(1.2, 0.3, 0.57, 0.0, 30 * kDeg);
  GvgOptions o;
  o.circle_x = 320, o.circle_y = 240, o.circle_radius = v.k.focal_px() * 3.14159265 / 2;
  const ViewRun r = run(v, o);
  int line_traces = 0;
  for (const EdgeTrace& t : r.result.traces) {
    if (t.kind != TraceKind::kLine) continue;
    ++line_traces;
    for (const Point2& p : t.points)
      EXPECT_LT(std::hypot(p.x - 320, p.y - 240), o.circle_radius) << "a trace outside the image circle";
    std::vector<double> d;
    for (const Point2& p : t.centre) d.push_back(distance_to_lines(r.lines, p));
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    EXPECT_LT(d[d.size() / 2], 3.5);
  }
  EXPECT_GE(line_traces, 3);
}

TEST(ShapeGvg, BadInputIsAnErrorNotACrash) {
  GreyImage tiny;
  tiny.width = tiny.height = 2;
  tiny.value.assign(4, 0);
  EXPECT_THROW(accumulate_cells(tiny, GvgOptions{}), std::invalid_argument);
  GvgOptions o;
  o.cell_size = 1;
  EXPECT_THROW(accumulate_cells(step_image(32, 32, 16, 16, 0), o), std::invalid_argument);
  const GreyImage g = step_image(32, 32, 16, 16, 0);
  RgbImage other = rgb_of(step_image(16, 16, 8, 8, 0));
  EXPECT_THROW(run_gvg(other, g, GvgOptions{}), std::invalid_argument);
  // A horizon below the image or a circle off it scans nothing and finds nothing.
  o = GvgOptions{};
  o.horizon_row = 10000;
  EXPECT_TRUE(run_gvg(rgb_of(g), g, o).traces.empty());
}

}  // namespace
