#include "host/shape/field_view.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace host {
namespace shape {
namespace {

constexpr double kPi = 3.14159265358979323846;

uint8_t clamp_byte(double v) { return static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v + 0.5); }

double segment_distance(Point2 p, Point2 a, Point2 b) {
  double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace

world::CameraIntrinsics vga_pinhole() {
  world::CameraIntrinsics k = world::pinhole_camera();
  k.width = 640, k.height = 480;
  return k;
}

world::CameraIntrinsics vga_fisheye() {
  world::CameraIntrinsics k = world::fisheye_camera();
  k.width = 640, k.height = 480;
  // The 180-degree image circle inscribed in the 480 rows, black around it
  // (thesis fig. 11.8): f = 320 px / 120 deg = 152.8 px, radius f pi/2 = 240 px.
  k.horizontal_fov_deg = 240;
  return k;
}

RgbImage render_view(const world::CameraIntrinsics& k, const world::CameraPose& pose, const world::CameraScene& scene,
                     const ViewNoise& noise) {
  const world::CameraFrame truth = world::render_truth(k, pose, scene);
  RgbImage image;
  image.width = k.width, image.height = k.height;
  image.rgb.resize(3 * static_cast<size_t>(k.width) * k.height);
  for (size_t i = 0; i < truth.truth.size(); ++i) {
    world::Rgb c = world::nominal_rgb(truth.truth[i]);
    image.rgb[3 * i] = c.r, image.rgb[3 * i + 1] = c.g, image.rgb[3 * i + 2] = c.b;
  }
  if (noise.blur) {
    const RgbImage sharp = image;
    for (int y = 1; y + 1 < image.height; ++y)
      for (int x = 1; x + 1 < image.width; ++x)
        for (int c = 0; c < 3; ++c) {
          int sum = 0;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) sum += (2 - std::abs(dx)) * (2 - std::abs(dy)) * sharp.pixel(x + dx, y + dy)[c];
          image.pixel(x, y)[c] = static_cast<uint8_t>((sum + 8) / 16);
        }
  }
  if (noise.sigma > 0) {
    std::mt19937 rng(noise.seed);
    std::normal_distribution<double> n(0.0, noise.sigma);
    for (uint8_t& v : image.rgb) v = clamp_byte(v + n(rng));
  }
  return image;
}

std::vector<std::vector<Point2>> projected_lines(const world::CameraIntrinsics& k, const world::CameraPose& pose,
                                                 const world::FieldGeometry& g) {
  std::vector<std::vector<Point2>> out;
  auto add_curve = [&](auto point_at, double length) {
    std::vector<Point2> run;
    const int n = std::max(2, static_cast<int>(length / 0.01));
    for (int i = 0; i <= n; ++i) {
      double p[3];
      point_at(static_cast<double>(i) / n, p);
      double u, v;
      if (world::project(k, pose, p, u, v) && u >= 0 && v >= 0 && u <= k.width && v <= k.height) {
        run.push_back({u - 0.5, v - 0.5});  // continuous image coordinates to pixel-centre ones
      } else if (!run.empty()) {
        out.push_back(run), run.clear();
      }
    }
    if (run.size() > 1) out.push_back(run);
  };
  for (const world::LineSegment& s : g.lines())
    add_curve([&](double t, double* p) { p[0] = s.x0 + t * (s.x1 - s.x0), p[1] = s.y0 + t * (s.y1 - s.y0), p[2] = 0; },
              std::hypot(s.x1 - s.x0, s.y1 - s.y0));
  const double r = g.centre_circle_diameter / 2;
  add_curve([&](double t, double* p) { p[0] = r * std::cos(2 * kPi * t), p[1] = r * std::sin(2 * kPi * t), p[2] = 0; },
            2 * kPi * r);
  return out;
}

double distance_to_lines(const std::vector<std::vector<Point2>>& lines, Point2 p) {
  double best = 1e9;
  for (const auto& line : lines)
    for (size_t i = 0; i + 1 < line.size(); ++i) best = std::min(best, segment_distance(p, line[i], line[i + 1]));
  return best;
}

bool ball_in_image(const world::CameraIntrinsics& k, const world::CameraPose& pose, const world::CameraScene& scene,
                   Point2& centre, double& radius_px) {
  double u, v;
  if (!world::project(k, pose, scene.ball, u, v)) return false;
  centre = {u - 0.5, v - 0.5};
  // The limb: points of the sphere seen edge-on, around the line of sight.
  double d[3], len = 0;
  for (int i = 0; i < 3; ++i) d[i] = scene.ball[i] - pose.position[i], len += d[i] * d[i];
  len = std::sqrt(len);
  const double radius = scene.geometry.ball_diameter / 2;
  double a[3] = {-d[1], d[0], 0}, an = std::hypot(a[0], a[1]);
  double b[3] = {d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0]};
  double bn = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  double sum = 0;
  int count = 0;
  for (int i = 0; i < 16; ++i) {
    double t = 2 * kPi * i / 16, p[3];
    for (int j = 0; j < 3; ++j) p[j] = scene.ball[j] + radius * (std::cos(t) * a[j] / an + std::sin(t) * b[j] / bn);
    if (world::project(k, pose, p, u, v)) sum += std::hypot(u - 0.5 - centre.x, v - 0.5 - centre.y), ++count;
  }
  radius_px = count ? sum / count : 0;
  return count > 0;
}

int horizon_row(const world::CameraIntrinsics& k, const world::CameraPose& pose) {
  // A carpet point 30 m ahead along the camera's heading.
  const double* r = pose.rotation;
  double heading = std::atan2(r[3], r[0]);
  double p[3] = {pose.position[0] + 30 * std::cos(heading), pose.position[1] + 30 * std::sin(heading), 0};
  double u, v;
  if (!world::project(k, pose, p, u, v)) return 0;
  return std::max(0, static_cast<int>(v) - 8);
}

}  // namespace shape
}  // namespace host
