#include "camera_blur.hpp"

#include <algorithm>
#include <cmath>
#include "vision_fw/colour_lut.hpp"

namespace host {
namespace world {

CameraPose pose_at(const CameraPose& pose, const CameraVelocity& velocity, double dt) {
  CameraPose out = pose;
  for (int i = 0; i < 3; ++i) out.position[i] = pose.position[i] + velocity.linear[i] * dt;
  const double* w = velocity.angular;
  const double rate = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (rate == 0.0 || dt == 0.0) return out;
  // dR/dt = [w]x R: R(dt) = exp([w]x dt) R, by Rodrigues about the unit axis a.
  const double a[3] = {w[0] / rate, w[1] / rate, w[2] / rate}, angle = rate * dt;
  const double s = std::sin(angle), c1 = 1.0 - std::cos(angle);
  const double K[9] = {0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0};
  double turn[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double kk = 0;
      for (int m = 0; m < 3; ++m) kk += K[3 * r + m] * K[3 * m + c];
      turn[3 * r + c] = (r == c ? 1.0 : 0.0) + s * K[3 * r + c] + c1 * kk;
    }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double sum = 0;
      for (int m = 0; m < 3; ++m) sum += turn[3 * r + m] * pose.rotation[3 * m + c];
      out.rotation[3 * r + c] = sum;
    }
  return out;
}

double exposure_motion_px(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene,
                          const CameraExposure& e) {
  if (e.time_s <= 0) return 0.0;
  const double* r = pose.rotation;
  const double* w = e.camera.angular;
  // The angular velocity in camera axes: along the optical axis (x) it
  // rolls the image, across it it pans and tilts.
  double wc[3];
  for (int col = 0; col < 3; ++col) wc[col] = r[col] * w[0] + r[3 + col] * w[1] + r[6 + col] * w[2];
  const double f = k.focal_px(), corner = std::hypot(k.width / 2.0, k.height / 2.0);
  const double* v = e.camera.linear;
  const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double nearest = std::max(pose.position[2], 0.1);
  const double camera_px = e.time_s * (f * std::hypot(wc[1], wc[2]) + corner * std::fabs(wc[0]) + f * speed / nearest);
  // The ball's track: from its start at the start pose to its end at the end.
  double ball_px = 0;
  const double* bv = e.ball_velocity;
  if (bv[0] != 0 || bv[1] != 0 || bv[2] != 0 || camera_px > 0) {
    const CameraPose start = pose_at(pose, e.camera, -e.time_s);
    const double ball0[3] = {scene.ball[0] - bv[0] * e.time_s, scene.ball[1] - bv[1] * e.time_s,
                             scene.ball[2] - bv[2] * e.time_s};
    // Only a ball in the view (either end within the frame's box, 10 px
    // out): near the camera's plane a pinhole's projection runs off to
    // infinity. At most the frame's diagonal.
    auto inside = [&](double u, double v) { return u > -10 && u < k.width + 10 && v > -10 && v < k.height + 10; };
    double u0, v0, u1, v1;
    if (project(k, start, ball0, u0, v0) && project(k, pose, scene.ball, u1, v1) &&
        (inside(u0, v0) || inside(u1, v1)))
      ball_px = std::min(std::hypot(u1 - u0, v1 - v0), 2 * corner);
  }
  return std::max(camera_px, ball_px);
}

int exposure_samples(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene,
                     const CameraExposure& e) {
  if (e.time_s <= 0) return 1;
  if (e.samples > 0) return e.samples;
  const double px = exposure_motion_px(k, pose, scene, e);
  const double step = e.step_px > 0 ? e.step_px : 1.0;
  return static_cast<int>(std::min<double>(std::max(1, e.max_samples), std::max(1.0, std::ceil(px / step))));
}

CameraFrame render_exposed(const CameraIntrinsics& k, const CameraPose& pose, const CameraScene& scene,
                           const CameraExposure& e, const CameraNoise& noise) {
  if (e.time_s <= 0) return render(k, pose, scene, noise);
  const int n = exposure_samples(k, pose, scene, e);
  auto scene_at = [&](double t) {
    CameraScene s = scene;
    for (int i = 0; i < 3; ++i) s.ball[i] = scene.ball[i] + e.ball_velocity[i] * t;
    return s;
  };
  if (n == 1) return render(k, pose_at(pose, e.camera, -e.time_s / 2), scene_at(-e.time_s / 2), noise);
  const size_t pixels = static_cast<size_t>(k.width) * k.height;
  std::vector<uint32_t> y(pixels, 0), cr(pixels, 0), cb(pixels, 0);
  std::vector<uint16_t> votes(pixels * vision_fw::kColourCount, 0);
  CameraFrame frame;
  for (int i = 0; i < n; ++i) {
    const double t = -e.time_s + e.time_s * (i + 0.5) / n;
    frame = render_truth(k, pose_at(pose, e.camera, t), scene_at(t));
    for (size_t p = 0; p < pixels; ++p) {
      y[p] += frame.y[p];
      cr[p] += frame.cr[p];
      cb[p] += frame.cb[p];
      ++votes[p * vision_fw::kColourCount + frame.truth[p]];
    }
  }
  // The sensor's 8-bit samples: the exposure's mean, rounded. The truth:
  // the class most sub-renders saw (ties: the lower code).
  const uint32_t half = static_cast<uint32_t>(n / 2);
  for (size_t p = 0; p < pixels; ++p) {
    frame.y[p] = static_cast<uint8_t>((y[p] + half) / n);
    frame.cr[p] = static_cast<uint8_t>((cr[p] + half) / n);
    frame.cb[p] = static_cast<uint8_t>((cb[p] + half) / n);
    const uint16_t* v = &votes[p * vision_fw::kColourCount];
    frame.truth[p] = static_cast<uint8_t>(std::max_element(v, v + vision_fw::kColourCount) - v);
  }
  encode_stream(frame, noise);
  return frame;
}

}  // namespace world
}  // namespace host
