// The shape-based vision on real robot-camera frames (HULKs, RoboCup SPL;
// ../shared/data/field-images, read at test time, never copied; see its
// SOURCES.md): GVG's line traces against the labelled field lines, and the
// ball detector on the one frame with a ball and the five without.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "host/shape/ball_search.hpp"
#include "host/shape/gvg.hpp"
#include "support/image.hpp"

namespace {

using namespace host::shape;

const char* const kFieldImages[] = {"hulks_field_1687078170", "hulks_field_1687078220", "hulks_field_1687084058",
                                    "hulks_field_1687086244", "hulks_field_1687088675"};

std::string path_of(const std::string& name, const char* ext) {
  return test_image::data_dir() + "/field-images/" + name + ext;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

struct Label {
  std::string name;
  double x0, y0, x1, y1;
  double distance(Point2 p) const {  // to the infinite line through the two points
    double dx = x1 - x0, dy = y1 - y0;
    return std::fabs((p.x - x0) * dy - (p.y - y0) * dx) / std::hypot(dx, dy);
  }
};

std::vector<Label> labels_of(const std::string& name) {
  std::ifstream in(path_of(name, ".lines.txt"));
  std::vector<Label> out;
  std::string text;
  while (std::getline(in, text)) {
    if (text.empty() || text[0] == '#') continue;
    std::istringstream f(text);
    Label l;
    if (f >> l.name >> l.x0 >> l.y0 >> l.x1 >> l.y1) out.push_back(l);
  }
  return out;
}

// The horizon's top-most row from HULKs' label file ("left_horizon_y", "right_horizon_y").
int horizon_of(const std::string& name) {
  std::ifstream in(path_of(name, ".json"));
  std::stringstream all;
  all << in.rdbuf();
  const std::string s = all.str();
  double top = 1e9;
  for (const char* key : {"\"left_horizon_y\":", "\"right_horizon_y\":"}) {
    size_t at = s.find(key);
    if (at != std::string::npos) top = std::min(top, std::strtod(s.c_str() + at + std::strlen(key), nullptr));
  }
  return top < 1e9 ? std::max(0, static_cast<int>(top)) : -1;
}

class ShapeRealImages : public testing::Test {
 protected:
  void SetUp() override {
    if (!exists(path_of(kFieldImages[0], ".ppm")))
      GTEST_SKIP() << path_of(kFieldImages[0], ".ppm") << " is missing (set FUMANOID_DATA_DIR)";
  }
};

// Each labelled line has a line trace along it: at least 5 centre points
// (80 px of line) within 8 px of it, their median distance under 3 px.
void expect_lines_traced(const GvgOptions& options, double max_median_px) {
  int labelled = 0, traced = 0;
  for (const char* name : kFieldImages) {
    const RgbImage image = read_image(path_of(name, ".ppm"));
    GvgOptions o = options;
    o.horizon_row = horizon_of(name);
    ASSERT_GE(o.horizon_row, 0) << name;
    const GvgResult r = run_gvg(image, luma_of(image), o);
    for (const Label& l : labels_of(name)) {
      ++labelled;
      // The trace that follows the label best: most centre points near it.
      size_t best_near = 0;
      double best_median = 1e9;
      for (const EdgeTrace& t : r.traces) {
        if (t.kind != TraceKind::kLine) continue;
        std::vector<double> near;
        for (const Point2& p : t.centre)
          if (l.distance(p) < 8) near.push_back(l.distance(p));
        if (near.size() <= best_near) continue;
        std::nth_element(near.begin(), near.begin() + near.size() / 2, near.end());
        best_near = near.size(), best_median = near[near.size() / 2];
      }
      std::printf("  %s %-16s %zu points, median %.2f px\n", name, l.name.c_str(), best_near, best_median);
      if (best_near >= 5 && best_median < max_median_px) ++traced;
    }
  }
  ASSERT_EQ(labelled, 15);
  EXPECT_GE(traced, 13) << "of the 15 labelled lines";
}

TEST_F(ShapeRealImages, GvgTracesLieOnTheLabelledLines) {
  GvgOptions all;  // table 11.1's optimisations (no image circle: not a fish-eye)
  all.optimise.random_line_skip = false;  // the random skip's gaps are tested on rendered views
  expect_lines_traced(all, 3.0);
}

TEST_F(ShapeRealImages, GvgWithoutOptimisationAndWithSobel) {
  GvgOptions o;
  o.optimise = GvgOptimisations{false, false, false, false};
  expect_lines_traced(o, 3.0);
  o.gradient = GradientOperator::kSobel;
  expect_lines_traced(o, 3.0);
}

TEST_F(ShapeRealImages, TheBallIsFoundWithFewFalsePositives) {
  // The ball (black and white, 10 cm) of hulks_rome_bottom_ball: centre
  // (312, 174), radius 38 px, read off the frame.
  // The SPL ball is black and white: luma edges (the colour channels add
  // the turf's texture and nothing of the ball's).
  BallOptions o;
  o.edges.colour = false;
  const RgbImage ball = read_image(test_image::data_dir() + "/field-images/hulks_rome_bottom_ball.ppm");
  const BallResult r = detect_balls(ball, o);
  ASSERT_FALSE(r.candidates.empty());
  const BallCandidate& best = r.candidates[0];
  EXPECT_LT(std::hypot(best.centre_x - 312, best.centre_y - 174), 15) << best.centre_x << ", " << best.centre_y;
  EXPECT_NEAR(best.radius, 38, 10);
  EXPECT_EQ(r.candidates.size(), 1u);
  std::printf("  ball frame: %zu candidates, %d calls\n", r.candidates.size(), r.calls);
  int false_positives = 0;
  for (const char* name : kFieldImages) {
    o.horizon_row = horizon_of(name);
    const BallResult none = detect_balls(read_image(path_of(name, ".ppm")), o);
    std::printf("  %s: %zu candidates, %d calls\n", name, none.candidates.size(), none.calls);
    false_positives += static_cast<int>(none.candidates.size());
  }
  // Measured 1 (21 without the radial test: the NAO robots' round white
  // parts, boxes beyond the field; docs/shape_vision.md).
  EXPECT_LE(false_positives, 3) << "over five frames without a ball";
  o.min_radial = 0;
  int without_radial = 0;
  for (const char* name : kFieldImages) {
    o.horizon_row = horizon_of(name);
    without_radial += static_cast<int>(detect_balls(read_image(path_of(name, ".ppm")), o).candidates.size());
  }
  EXPECT_GT(without_radial, false_positives);
}

}  // namespace
