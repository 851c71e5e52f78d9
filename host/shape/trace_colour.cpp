#include "host/shape/trace_colour.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace host {
namespace shape {
namespace {

constexpr double kBrightProbe = 2.0, kDarkProbe = 3.0;  // pixels from the edge into each side
constexpr int kMaxLineWidth = 64;                        // pixels: a line at the robot's feet, VGA

Colour colour_at(const RgbImage& image, double x, double y) {
  int ix = static_cast<int>(std::lround(x)), iy = static_cast<int>(std::lround(y));
  if (ix < 0 || iy < 0 || ix >= image.width || iy >= image.height) return Colour::kUnknown;
  const uint8_t* p = image.pixel(ix, iy);
  return colour_of_rgb(p[0], p[1], p[2]);
}

Colour majority(const int votes[]) {
  int best = 0;
  for (int c = 1; c < static_cast<int>(Colour::kCount); ++c)
    if (votes[c] > votes[best]) best = c;
  return static_cast<Colour>(best);
}

bool is_goal_colour(Colour c) { return c == Colour::kYellow || c == Colour::kBlue; }

}  // namespace

void add_colour(const RgbImage& image, const CellGrid& grid, const ErChain& chain, EdgeTrace& trace) {
  int bright[static_cast<int>(Colour::kCount)] = {}, dark[static_cast<int>(Colour::kCount)] = {};
  double vertical = 0;
  std::vector<Point2> normals;
  normals.reserve(chain.size());
  for (size_t i = 0; i < chain.size(); ++i) {
    const EdgeRepresenter& er = grid.ers[chain[i]];
    double norm = std::hypot(static_cast<double>(er.gx), static_cast<double>(er.gy));
    Point2 n{er.gx / norm, er.gy / norm};
    normals.push_back(n);
    const Point2 p = trace.points[i];
    ++bright[static_cast<int>(colour_at(image, p.x + kBrightProbe * n.x, p.y + kBrightProbe * n.y))];
    ++dark[static_cast<int>(colour_at(image, p.x - kDarkProbe * n.x, p.y - kDarkProbe * n.y))];
    vertical += std::fabs(n.x);  // a vertical edge has a horizontal gradient
  }
  trace.bright_side = majority(bright);
  trace.dark_side = majority(dark);
  const bool upright = vertical > 0.8 * chain.size();
  const Colour b = trace.bright_side, d = trace.dark_side;
  if (b == Colour::kOrange || d == Colour::kOrange) trace.kind = TraceKind::kBall;
  else if (is_goal_colour(b) || is_goal_colour(d)) trace.kind = TraceKind::kGoal;
  else if (b == Colour::kWhite && d == Colour::kGreen) trace.kind = TraceKind::kLine;
  else if (b == Colour::kWhite && upright) trace.kind = TraceKind::kGoal;
  else trace.kind = TraceKind::kOther;
  if (trace.kind != TraceKind::kLine) return;
  // A line's middle: walk from the edge into the white to its far side,
  // then take the median of 5 neighbouring widths so that one probe
  // through a gap or a crossing does not move the middle.
  std::vector<double> widths;
  for (size_t i = 0; i < chain.size(); ++i) {
    const Point2 p = trace.points[i], n = normals[i];
    int t = 1;
    while (t < kMaxLineWidth && colour_at(image, p.x + t * n.x, p.y + t * n.y) == Colour::kWhite) ++t;
    widths.push_back(t - 0.5);  // the last white pixel's far half
  }
  double width_sum = 0;
  for (size_t i = 0; i < chain.size(); ++i) {
    size_t lo = i >= 2 ? i - 2 : 0, hi = std::min(chain.size(), i + 3);
    std::vector<double> near(widths.begin() + lo, widths.begin() + hi);
    std::nth_element(near.begin(), near.begin() + near.size() / 2, near.end());
    const double width = near[near.size() / 2];
    width_sum += width;
    const Point2 p = trace.points[i], n = normals[i];
    trace.centre.push_back({p.x + 0.5 * width * n.x, p.y + 0.5 * width * n.y});
  }
  trace.width_px = width_sum / chain.size();
}

}  // namespace shape
}  // namespace host
