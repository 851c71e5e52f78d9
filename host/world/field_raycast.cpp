#include "field_raycast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include "vision_fw/colour_lut.hpp"

namespace host {
namespace world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEpsilon = 1e-9;

double segment_distance(const LineSegment& s, double x, double y) {
  double dx = s.x1 - s.x0, dy = s.y1 - s.y0, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((x - s.x0) * dx + (y - s.y0) * dy) / len2 : 0.0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return std::hypot(x - (s.x0 + t * dx), y - (s.y0 + t * dy));
}

// Slab test: the entry distance, or infinity.
double ray_box(const double o[3], const double d[3], const double lo[3], const double hi[3]) {
  double t0 = 0.0, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(d[i]) < kEpsilon) {
      if (o[i] < lo[i] || o[i] > hi[i]) return kInf;
      continue;
    }
    double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    if (a > t0) t0 = a;
    if (b < t1) t1 = b;
    if (t0 > t1) return kInf;
  }
  return t0 > kEpsilon ? t0 : kInf;
}

}  // namespace

FieldRaycast::FieldRaycast(const FieldGeometry& geometry, const double ball_centre[3])
    : g_(geometry), lines_(geometry.lines()) {
  for (int i = 0; i < 3; ++i) ball_[i] = ball_centre[i];
  const FieldGeometry& g = g_;
  // The goals exactly as the ODE field has them.
  for (const FieldGeometry::Box& b : g.goal_boxes()) {
    Box box;
    for (int i = 0; i < 3; ++i) box.lo[i] = b.centre[i] - b.size[i] / 2, box.hi[i] = b.centre[i] + b.size[i] / 2;
    box.object = b.yellow ? vision_fw::kYellow : vision_fw::kBlue;
    boxes_.push_back(box);
  }
  double py = g.width / 2 + g.pole_offset;
  poles_.push_back(Pole{0, py, {vision_fw::kYellow, vision_fw::kBlue, vision_fw::kYellow}});
  poles_.push_back(Pole{0, -py, {vision_fw::kBlue, vision_fw::kYellow, vision_fw::kBlue}});
}

void FieldRaycast::set_boxes(const std::vector<SceneBox>& boxes) {
  scene_boxes_ = boxes;
  groups_.clear();
  for (std::size_t i = 0; i < boxes.size();) {
    std::size_t j = i;
    Group g{{0, 0, 0}, 0, i, 0};
    while (j < boxes.size() && boxes[j].group == boxes[i].group) {
      for (int a = 0; a < 3; ++a) g.centre[a] += boxes[j].centre[a];
      ++j;
    }
    g.count = j - i;
    for (int a = 0; a < 3; ++a) g.centre[a] /= static_cast<double>(g.count);
    for (std::size_t k = i; k < j; ++k) {
      const SceneBox& b = boxes[k];
      const double reach = std::hypot(std::hypot(b.centre[0] - g.centre[0], b.centre[1] - g.centre[1]),
                                      b.centre[2] - g.centre[2]) +
                           std::hypot(std::hypot(b.half[0], b.half[1]), b.half[2]);
      g.radius = std::max(g.radius, reach);
    }
    groups_.push_back(g);
    i = j;
  }
}

uint8_t FieldRaycast::carpet_class(double x, double y) const {
  const FieldGeometry& g = g_;
  if (std::fabs(x) > g.length / 2 + g.carpet_margin || std::fabs(y) > g.width / 2 + g.carpet_margin)
    return vision_fw::kUnknown;
  double half = g.line_width / 2;
  if (std::fabs(std::hypot(x, y) - g.centre_circle_diameter / 2) <= half) return vision_fw::kWhite;
  for (const LineSegment& s : lines_)
    if (segment_distance(s, x, y) <= half) return vision_fw::kWhite;
  return vision_fw::kGreen;
}

uint8_t FieldRaycast::cast(const double o[3], const double d[3], double& distance) const {
  double best = kInf;
  uint8_t object = vision_fw::kUnknown;
  auto consider = [&](double t, uint8_t c) {
    if (t > kEpsilon && t < best) best = t, object = c;
  };
  if (d[2] < -kEpsilon) {
    double t = -o[2] / d[2];
    if (t < best) consider(t, carpet_class(o[0] + t * d[0], o[1] + t * d[1]));
  }
  {  // the ball
    double r = g_.ball_diameter / 2, oc[3], b = 0, c = 0;
    for (int i = 0; i < 3; ++i) oc[i] = o[i] - ball_[i], b += oc[i] * d[i], c += oc[i] * oc[i];
    double disc = b * b - (c - r * r);
    if (disc >= 0) consider(-b - std::sqrt(disc), vision_fw::kOrange);
  }
  for (const Box& box : boxes_) consider(ray_box(o, d, box.lo, box.hi), box.object);
  for (const Group& g : groups_) {
    // The group's bounding sphere first: most rays miss a robot.
    double oc[3], b = 0, c = 0;
    for (int i = 0; i < 3; ++i) oc[i] = o[i] - g.centre[i], b += oc[i] * d[i], c += oc[i] * oc[i];
    if (b * b - (c - g.radius * g.radius) < 0 || (b > 0 && c > g.radius * g.radius)) continue;
    for (std::size_t k = g.first; k < g.first + g.count; ++k) {
      // The ray in the box's axes (R^T), then the slab test against +-half.
      const SceneBox& s = scene_boxes_[k];
      double lo[3], hi[3], ob[3], db[3];
      for (int i = 0; i < 3; ++i) {
        ob[i] = db[i] = 0;
        for (int j = 0; j < 3; ++j) {
          ob[i] += s.rotation[3 * j + i] * (o[j] - s.centre[j]);
          db[i] += s.rotation[3 * j + i] * d[j];
        }
        lo[i] = -s.half[i], hi[i] = s.half[i];
      }
      consider(ray_box(ob, db, lo, hi), s.object);
    }
  }
  const double r = g_.pole_diameter / 2, h = g_.pole_height;
  for (const Pole& p : poles_) {
    // The side: |o_xy + t d_xy - c|^2 = r^2, entering from outside.
    double ox = o[0] - p.x, oy = o[1] - p.y, a = d[0] * d[0] + d[1] * d[1];
    if (a > kEpsilon) {
      double b = ox * d[0] + oy * d[1], c = ox * ox + oy * oy - r * r, disc = b * b - a * c;
      if (disc >= 0) {
        double t = (-b - std::sqrt(disc)) / a, z = o[2] + t * d[2];
        if (z >= 0 && z <= h) consider(t, p.segments[z < h / 3 ? 0 : z < 2 * h / 3 ? 1 : 2]);
      }
    }
    if (std::fabs(d[2]) > kEpsilon) {  // the top cap
      double t = (h - o[2]) / d[2], x = ox + t * d[0], y = oy + t * d[1];
      if (x * x + y * y <= r * r) consider(t, p.segments[2]);
    }
  }
  distance = best;
  return object;
}

}  // namespace world
}  // namespace host
