#include "camera.hpp"

#include <cmath>
#include <random>
#include "host/world/field_raycast.hpp"
#include "vision_fw/colour_lut.hpp"

namespace host {
namespace world {
namespace {

constexpr double kPi = 3.14159265358979323846;

uint8_t clamp_byte(double v) { return static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v + 0.5); }

// ITU-R BT.601, 8-bit studio range (as tests/support/image.hpp and the OV sensors).
void ycrcb_of_rgb(Rgb c, uint8_t& y, uint8_t& cr, uint8_t& cb) {
  y = clamp_byte(16 + (65.481 * c.r + 128.553 * c.g + 24.966 * c.b) / 255);
  cb = clamp_byte(128 + (-37.797 * c.r - 74.203 * c.g + 112.0 * c.b) / 255);
  cr = clamp_byte(128 + (112.0 * c.r - 93.786 * c.g - 18.214 * c.b) / 255);
}

}  // namespace

double CameraIntrinsics::focal_px() const {
  double half = horizontal_fov_deg * kPi / 360.0;
  return lens == Lens::kPinhole ? (width / 2.0) / std::tan(half) : (width / 2.0) / half;
}

CameraIntrinsics pinhole_camera() { return CameraIntrinsics{}; }

CameraIntrinsics fisheye_camera() {
  CameraIntrinsics k;
  k.lens = Lens::kFisheye;
  k.horizontal_fov_deg = 160.0;
  return k;
}

CameraPose camera_looking(double x, double y, double z, double yaw, double pitch_down) {
  double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch_down), sp = std::sin(pitch_down);
  const double forward[3] = {cy * cp, sy * cp, -sp}, left[3] = {-sy, cy, 0}, up[3] = {cy * sp, sy * sp, cp};
  CameraPose pose{{x, y, z}, {}};
  for (int row = 0; row < 3; ++row) {
    pose.rotation[3 * row + 0] = forward[row];
    pose.rotation[3 * row + 1] = left[row];
    pose.rotation[3 * row + 2] = up[row];
  }
  return pose;
}

bool pixel_ray(const CameraIntrinsics& k, double u, double v, double ray[3]) {
  double f = k.focal_px(), du = u - k.cx(), dv = v - k.cy();
  if (k.lens == Lens::kPinhole) {
    double n = std::sqrt(f * f + du * du + dv * dv);
    ray[0] = f / n, ray[1] = -du / n, ray[2] = -dv / n;
    return true;
  }
  double r = std::hypot(du, dv), theta = r / f;
  if (theta > kPi / 2) return false;  // a 180-degree lens: black outside its image circle
  double s = r > 0 ? std::sin(theta) / r : 0.0;
  ray[0] = std::cos(theta), ray[1] = -du * s, ray[2] = -dv * s;
  return true;
}

bool project(const CameraIntrinsics& k, const CameraPose& pose, const double point[3], double& u, double& v) {
  double w[3], c[3];
  for (int i = 0; i < 3; ++i) w[i] = point[i] - pose.position[i];
  for (int col = 0; col < 3; ++col)  // camera from world: the transpose
    c[col] = pose.rotation[col] * w[0] + pose.rotation[3 + col] * w[1] + pose.rotation[6 + col] * w[2];
  double f = k.focal_px();
  if (k.lens == Lens::kPinhole) {
    if (c[0] <= 0) return false;
    u = k.cx() - f * c[1] / c[0];
    v = k.cy() - f * c[2] / c[0];
    return true;
  }
  double lateral = std::hypot(c[1], c[2]), theta = std::atan2(lateral, c[0]);
  if (theta > kPi / 2) return false;
  double s = lateral > 0 ? f * theta / lateral : 0.0;
  u = k.cx() - s * c[1];
  v = k.cy() - s * c[2];
  return true;
}

Rgb nominal_rgb(uint8_t object) {
  switch (object) {
    case vision_fw::kOrange: return {255, 110, 0};
    case vision_fw::kYellow: return {250, 220, 0};
    case vision_fw::kBlue: return {0, 70, 210};
    case vision_fw::kGreen: return {30, 140, 40};
    case vision_fw::kWhite: return {240, 240, 240};
    case vision_fw::kBlack: return {20, 20, 20};
    case vision_fw::kCyan: return {0, 200, 220};
    case vision_fw::kMagenta: return {220, 0, 200};
    default: return {128, 128, 128};  // the hall's grey background, the floor
  }
}

CameraFrame render_truth(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene) {
  FieldRaycast field(scene.geometry, scene.ball);
  field.set_boxes(scene.boxes);
  CameraFrame frame;
  frame.width = k.width;
  frame.height = k.height;
  size_t n = static_cast<size_t>(k.width) * k.height;
  frame.truth.assign(n, 0);
  frame.y.assign(n, 0);
  frame.cr.assign(n, 0);
  frame.cb.assign(n, 0);
  uint8_t lut_y[vision_fw::kColourCount], lut_cr[vision_fw::kColourCount], lut_cb[vision_fw::kColourCount];
  for (uint8_t c = 0; c < vision_fw::kColourCount; ++c) ycrcb_of_rgb(nominal_rgb(c), lut_y[c], lut_cr[c], lut_cb[c]);
  const double* r = pose.rotation;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      double ray[3], distance;
      uint8_t object = vision_fw::kBlack;
      if (pixel_ray(k, u + 0.5, v + 0.5, ray)) {
        const double dir[3] = {r[0] * ray[0] + r[1] * ray[1] + r[2] * ray[2],
                               r[3] * ray[0] + r[4] * ray[1] + r[5] * ray[2],
                               r[6] * ray[0] + r[7] * ray[1] + r[8] * ray[2]};
        object = field.cast(pose.position, dir, distance);
      }
      size_t i = static_cast<size_t>(v) * k.width + u;
      frame.truth[i] = object;
      frame.y[i] = lut_y[object];
      frame.cr[i] = lut_cr[object];
      frame.cb[i] = lut_cb[object];
    }
  }
  return frame;
}

CameraFrame render(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene,
                   const CameraNoise& noise) {
  CameraFrame frame = render_truth(k, pose, scene);
  encode_stream(frame, noise);
  return frame;
}

void encode_stream(CameraFrame& frame, const CameraNoise& noise) {
  std::mt19937 rng(noise.seed);
  std::normal_distribution<double> y_noise(0.0, noise.y_sigma), c_noise(0.0, noise.chroma_sigma);
  auto noisy = [&](double value, std::normal_distribution<double>& d) {
    double sigma = d.stddev();
    return static_cast<uint8_t>(clamp_byte(sigma > 0 ? value + d(rng) : value) >> 4);
  };
  int w = frame.width;
  frame.stream.assign(static_cast<size_t>(2) * w * frame.height, 0);
  for (int v = 0; v < frame.height; ++v) {
    uint8_t* out = &frame.stream[static_cast<size_t>(2) * w * v];
    for (int u = 0; u + 1 < w; u += 2) {
      size_t i = static_cast<size_t>(v) * w + u;
      // 4:2:2: the pair's chroma is the mean of its two pixels'.
      out[2 * u + 0] = noisy((frame.cb[i] + frame.cb[i + 1]) / 2.0, c_noise);
      out[2 * u + 1] = noisy(frame.y[i], y_noise);
      out[2 * u + 2] = noisy((frame.cr[i] + frame.cr[i + 1]) / 2.0, c_noise);
      out[2 * u + 3] = noisy(frame.y[i + 1], y_noise);
    }
  }
}

uint16_t CameraFrame::code_at(int u, int v) const {
  const uint8_t* pair = &stream[static_cast<size_t>(2) * width * v + 2 * (u & ~1)];
  return vision_fw::colour_code(pair[1 + 2 * (u & 1)], pair[2], pair[0]);
}

}  // namespace world
}  // namespace host
