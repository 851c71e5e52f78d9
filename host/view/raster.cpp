#include "host/view/raster.hpp"

#include <algorithm>
#include <cmath>

namespace host {
namespace view {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kNear = 0.02;  // m: triangles are clipped here
const double kLight[3] = {0.35, 0.25, 0.9};  // towards the light (normalised below)

void sub(const double a[3], const double b[3], double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = a[i] - b[i];
}
void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1], out[1] = a[2] * b[0] - a[0] * b[2], out[2] = a[0] * b[1] - a[1] * b[0];
}
double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
void normalise(double v[3]) {
  double n = std::sqrt(dot(v, v));
  if (n > 0)
    for (int i = 0; i < 3; ++i) v[i] /= n;
}
}  // namespace

Raster::Raster(int width, int height, const ViewCamera& c, Colour background)
    : image_(width, height, background), inv_depth_(static_cast<size_t>(width) * height, 0.0f) {
  for (int i = 0; i < 3; ++i) eye_[i] = c.eye[i];
  sub(c.target, c.eye, forward_);
  normalise(forward_);
  const double z_up[3] = {0, 0, 1};
  cross(forward_, z_up, right_);
  if (dot(right_, right_) < 1e-12) right_[0] = 1, right_[1] = right_[2] = 0;  // looking straight down
  normalise(right_);
  cross(right_, forward_, up_);
  focal_px_ = 0.5 * height / std::tan(0.5 * c.fov_deg * kPi / 180.0);
}

bool Raster::project(const double p[3], double& u, double& v) const {
  double d[3];
  sub(p, eye_, d);
  double z = dot(d, forward_);
  if (z <= kNear) return false;
  u = 0.5 * image_.width + focal_px_ * dot(d, right_) / z;
  v = 0.5 * image_.height - focal_px_ * dot(d, up_) / z;
  return true;
}

void Raster::triangle(const double a[3], const double b[3], const double c[3], Colour colour) {
  double e1[3], e2[3], n[3];
  sub(b, a, e1);
  sub(c, a, e2);
  cross(e1, e2, n);
  normalise(n);
  double light[3] = {kLight[0], kLight[1], kLight[2]};
  normalise(light);
  double shade = 0.45 + 0.55 * std::fabs(dot(n, light));
  Colour lit{static_cast<uint8_t>(std::min(255.0, colour.r * shade)), static_cast<uint8_t>(std::min(255.0, colour.g * shade)),
             static_cast<uint8_t>(std::min(255.0, colour.b * shade))};
  // Camera coordinates, then the polygon clipped at the near plane.
  double cam[3][3];
  const double* in[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    double d[3];
    sub(in[k], eye_, d);
    cam[k][0] = dot(d, right_), cam[k][1] = dot(d, up_), cam[k][2] = dot(d, forward_);
  }
  double poly[4][3];
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    const double* p = cam[k];
    const double* q = cam[(k + 1) % 3];
    bool pin = p[2] > kNear, qin = q[2] > kNear;
    if (pin) std::copy(p, p + 3, poly[count++]);
    if (pin != qin) {
      double t = (kNear - p[2]) / (q[2] - p[2]);
      for (int i = 0; i < 3; ++i) poly[count][i] = p[i] + t * (q[i] - p[i]);
      ++count;
    }
  }
  if (count < 3) return;
  double screen[4][3];
  for (int k = 0; k < count; ++k) {
    screen[k][0] = 0.5 * image_.width + focal_px_ * poly[k][0] / poly[k][2];
    screen[k][1] = 0.5 * image_.height - focal_px_ * poly[k][1] / poly[k][2];
    screen[k][2] = 1.0 / poly[k][2];
  }
  double tri[9];
  for (int k = 1; k + 1 < count; ++k) {
    std::copy(screen[0], screen[0] + 3, tri);
    std::copy(screen[k], screen[k] + 3, tri + 3);
    std::copy(screen[k + 1], screen[k + 1] + 3, tri + 6);
    fill(tri, lit);
  }
}

void Raster::fill(const double* s, Colour colour) {
  const double *p0 = s, *p1 = s + 3, *p2 = s + 6;
  double area = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
  if (std::fabs(area) < 1e-12) return;
  int x0 = std::max(0, static_cast<int>(std::floor(std::min({p0[0], p1[0], p2[0]}))));
  int x1 = std::min(image_.width - 1, static_cast<int>(std::ceil(std::max({p0[0], p1[0], p2[0]}))));
  int y0 = std::max(0, static_cast<int>(std::floor(std::min({p0[1], p1[1], p2[1]}))));
  int y1 = std::min(image_.height - 1, static_cast<int>(std::ceil(std::max({p0[1], p1[1], p2[1]}))));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      double px = x + 0.5, py = y + 0.5;
      double w0 = ((p1[0] - px) * (p2[1] - py) - (p2[0] - px) * (p1[1] - py)) / area;
      double w1 = ((p2[0] - px) * (p0[1] - py) - (p0[0] - px) * (p2[1] - py)) / area;
      double w2 = 1.0 - w0 - w1;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      // 1/z is linear in screen space: the depth test on it, nearer = larger.
      float inv_z = static_cast<float>(w0 * p0[2] + w1 * p1[2] + w2 * p2[2]);
      float& best = inv_depth_[static_cast<size_t>(y) * image_.width + x];
      if (inv_z <= best) continue;
      best = inv_z;
      image_.at(x, y) = colour;
    }
  }
}

void Raster::box(const double c[3], const double r[9], const double size[3], Colour colour) {
  double corner[8][3];
  for (int k = 0; k < 8; ++k) {
    double local[3] = {(k & 1 ? 0.5 : -0.5) * size[0], (k & 2 ? 0.5 : -0.5) * size[1], (k & 4 ? 0.5 : -0.5) * size[2]};
    for (int i = 0; i < 3; ++i) corner[k][i] = c[i] + r[3 * i] * local[0] + r[3 * i + 1] * local[1] + r[3 * i + 2] * local[2];
  }
  static const int kFaces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& f : kFaces) {
    triangle(corner[f[0]], corner[f[1]], corner[f[2]], colour);
    triangle(corner[f[0]], corner[f[2]], corner[f[3]], colour);
  }
}

void Raster::sphere(const double c[3], double radius, Colour colour) {
  constexpr int kLat = 8, kLon = 12;
  auto point = [&](int i, int j, double out[3]) {
    double theta = kPi * i / kLat, phi = 2 * kPi * j / kLon;
    out[0] = c[0] + radius * std::sin(theta) * std::cos(phi);
    out[1] = c[1] + radius * std::sin(theta) * std::sin(phi);
    out[2] = c[2] + radius * std::cos(theta);
  };
  for (int i = 0; i < kLat; ++i) {
    for (int j = 0; j < kLon; ++j) {
      double a[3], b[3], d[3], e[3];
      point(i, j, a), point(i + 1, j, b), point(i + 1, j + 1, d), point(i, j + 1, e);
      if (i > 0) triangle(a, b, e, colour);
      if (i + 1 < kLat) triangle(b, d, e, colour);
    }
  }
}

void Raster::ground_quad(const double xy[8], double height, Colour colour) {
  double p[4][3];
  for (int k = 0; k < 4; ++k) p[k][0] = xy[2 * k], p[k][1] = xy[2 * k + 1], p[k][2] = height;
  triangle(p[0], p[1], p[2], colour);
  triangle(p[0], p[2], p[3], colour);
}

void draw_rectangle(Image& image, int x0, int y0, int x1, int y1, Colour colour) {
  auto put = [&](int x, int y) {
    if (x >= 0 && y >= 0 && x < image.width && y < image.height) image.at(x, y) = colour;
  };
  for (int x = x0; x <= x1; ++x) put(x, y0), put(x, y1);
  for (int y = y0; y <= y1; ++y) put(x0, y), put(x1, y);
}

void blit_scaled(Image& target, const Image& source, int x, int y, int scale) {
  for (int sy = 0; sy < source.height * scale; ++sy)
    for (int sx = 0; sx < source.width * scale; ++sx) {
      int tx = x + sx, ty = y + sy;
      if (tx >= 0 && ty >= 0 && tx < target.width && ty < target.height)
        target.at(tx, ty) = source.at(sx / scale, sy / scale);
    }
}

}  // namespace view
}  // namespace host
