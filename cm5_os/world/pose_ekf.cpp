#include "pose_ekf.hpp"

#include <math.h>

namespace world {

EkfNoise default_ekf_noise() { return EkfNoise{0.15f, 0.15f, 0.10f, 0.06f, 0.10f, 12.0f, 10}; }

namespace {

enum { kXX, kXY, kXT, kYY, kYT, kTT };
constexpr float kLineSearchMetres = 1.5f;

// Element (r, c) of the symmetric covariance.
// (a <= b: row a of the upper triangle starts at a (5 - a) / 2.)
float cov_at(const float* c, uint8_t r, uint8_t col) {
  const uint8_t a = r < col ? r : col, b = r < col ? col : r;
  return c[a * (5 - a) / 2 + b];
}

// One scalar measurement with Jacobian h and variance r (EKF update,
// Thrun et al., Probabilistic Robotics, table 3.3): K = P h' / s,
// mean += K innovation, P -= K K' s.
void apply_scalar(PoseEkf& ekf, const float h[3], float innovation, float r) {
  float ph[3];
  for (uint8_t i = 0; i < 3; ++i)
    ph[i] = cov_at(ekf.cov, i, 0) * h[0] + cov_at(ekf.cov, i, 1) * h[1] + cov_at(ekf.cov, i, 2) * h[2];
  const float s = h[0] * ph[0] + h[1] * ph[1] + h[2] * ph[2] + r;
  float k[3];
  for (uint8_t i = 0; i < 3; ++i) k[i] = ph[i] / s;
  ekf.mean.x += k[0] * innovation;
  ekf.mean.y += k[1] * innovation;
  ekf.mean.theta = wrap_angle(ekf.mean.theta + k[2] * innovation);
  ekf.cov[kXX] -= k[0] * k[0] * s;
  ekf.cov[kXY] -= k[0] * k[1] * s;
  ekf.cov[kXT] -= k[0] * k[2] * s;
  ekf.cov[kYY] -= k[1] * k[1] * s;
  ekf.cov[kYT] -= k[1] * k[2] * s;
  ekf.cov[kTT] -= k[2] * k[2] * s;
}

// a P b' for Jacobian rows a and b (P symmetric: 9 products, not 18).
float cross(const float* c, const float a[3], const float b[3]) {
  return a[0] * (c[kXX] * b[0] + c[kXY] * b[1] + c[kXT] * b[2]) + a[1] * (c[kXY] * b[0] + c[kYY] * b[1] + c[kYT] * b[2]) +
         a[2] * (c[kXT] * b[0] + c[kYT] * b[1] + c[kTT] * b[2]);
}

float quad(const float* c, const float h[3]) { return cross(c, h, h); }

// After too many rejections the estimate has lost the robot: widen the
// covariance and let the next measurements in.
void note_rejection(PoseEkf& ekf, const EkfNoise& noise) {
  ++ekf.rejected;
  ekf.doubt = static_cast<uint8_t>(ekf.doubt + 2);
  if (ekf.doubt < 2 * noise.lost_after) return;
  ekf.cov[kXX] += 1.0f;
  ekf.cov[kYY] += 1.0f;
  ekf.cov[kTT] += 1.0f;
  ekf.doubt = 0;
  ekf.ungated_left = static_cast<uint8_t>(3 * noise.lost_after);
}

// Whether a measurement with this innovation^2 and variance passes.
bool passes_gate(PoseEkf& ekf, float distance_squared, float variance, const EkfNoise& noise) {
  if (ekf.ungated_left) {
    --ekf.ungated_left;
    return true;
  }
  return distance_squared <= noise.gate * variance;
}

void note_acceptance(PoseEkf& ekf) {
  ++ekf.accepted;
  if (ekf.doubt) --ekf.doubt;
}

// The line foot's Jacobian rows (d foot / d (x, y, theta)) at the pose,
// c and s its heading's cosine and sine.
void line_jacobian(const Pose2& pose, float c, float s, const FieldLine& line, float hx[3], float hy[3]) {
  if (line.along_x) {  // world vector (0, d), d = offset - y: foot = (d s, d c)
    const float d = line.offset - pose.y;
    hx[0] = 0, hx[1] = -s, hx[2] = d * c;
    hy[0] = 0, hy[1] = -c, hy[2] = -d * s;
  } else {  // world vector (d, 0), d = offset - x: foot = (d c, -d s)
    const float d = line.offset - pose.x;
    hx[0] = -c, hx[1] = 0, hx[2] = -d * s;
    hy[0] = s, hy[1] = 0, hy[2] = -d * c;
  }
}

}  // namespace

void ekf_reset(PoseEkf& ekf, const Pose2& pose, float sigma_xy, float sigma_theta) {
  ekf = PoseEkf{};
  ekf.mean = pose;
  ekf.mean.theta = wrap_angle(pose.theta);
  ekf.cov[kXX] = ekf.cov[kYY] = sigma_xy * sigma_xy;
  ekf.cov[kTT] = sigma_theta * sigma_theta;
}

// Motion model: x' = x + R(theta) (dx, dy), theta' = theta + dtheta.
// P' = G P G' + V M V', G the Jacobian in the state, V = R(theta) for the
// translation, M the step's noise in the robot's frame.
void ekf_predict(PoseEkf& ekf, const Odometry& step, const EkfNoise& noise) {
  const float c = cosf(ekf.mean.theta), s = sinf(ekf.mean.theta);
  const float gx = -step.dx * s - step.dy * c, gy = step.dx * c - step.dy * s;  // d(x', y')/d theta
  ekf.mean.x += step.dx * c - step.dy * s;
  ekf.mean.y += step.dx * s + step.dy * c;
  ekf.mean.theta = wrap_angle(ekf.mean.theta + step.dtheta);

  float* p = ekf.cov;
  const float xx = p[kXX] + 2 * gx * p[kXT] + gx * gx * p[kTT];
  const float xy = p[kXY] + gx * p[kYT] + gy * p[kXT] + gx * gy * p[kTT];
  const float xt = p[kXT] + gx * p[kTT];
  const float yy = p[kYY] + 2 * gy * p[kYT] + gy * gy * p[kTT];
  const float yt = p[kYT] + gy * p[kTT];
  p[kXX] = xx, p[kXY] = xy, p[kXT] = xt, p[kYY] = yy, p[kYT] = yt;

  const float walked = sqrtf(step.dx * step.dx + step.dy * step.dy);
  const float st = noise.odo_translation_fraction * walked + 0.002f;
  const float sr = noise.odo_rotation_fraction * fabsf(step.dtheta) + noise.odo_rotation_per_metre * walked + 0.002f;
  // V M V' with M = diag(st^2, st^2, sr^2): the translation part is
  // isotropic, so rotating it changes nothing.
  p[kXX] += st * st;
  p[kYY] += st * st;
  p[kTT] += sr * sr;
}

float expected_bearing(const Pose2& pose, const Point2& landmark) {
  return wrap_angle(atan2f(landmark.y - pose.y, landmark.x - pose.x) - pose.theta);
}

namespace {

// expected_line_foot with the heading's cosine and sine given (an update
// tries every line at one pose: the trigonometry once, not per line).
bool line_foot(const Pose2& pose, float c, float s, const FieldLine& line, Point2& foot) {
  const float kMargin = 0.3f;
  const float along = line.along_x ? pose.x : pose.y;
  if (along < line.from - kMargin || along > line.to + kMargin) return false;
  const float wx = line.along_x ? 0 : line.offset - pose.x, wy = line.along_x ? line.offset - pose.y : 0;
  foot.x = wx * c + wy * s;
  foot.y = -wx * s + wy * c;
  return true;
}

}  // namespace

bool expected_line_foot(const Pose2& pose, const FieldLine& line, Point2& foot) {
  return line_foot(pose, cosf(pose.theta), sinf(pose.theta), line, foot);
}

bool ekf_update_bearing(PoseEkf& ekf, const Point2& landmark, float bearing, const EkfNoise& noise) {
  const float dx = landmark.x - ekf.mean.x, dy = landmark.y - ekf.mean.y;
  const float q = dx * dx + dy * dy;
  if (q < 0.01f) return false;  // on top of it: the bearing says nothing
  const float h[3] = {dy / q, -dx / q, -1.0f};
  const float innovation = wrap_angle(bearing - expected_bearing(ekf.mean, landmark));
  const float r = noise.bearing_sigma * noise.bearing_sigma;
  const float s = quad(ekf.cov, h) + r;
  if (!passes_gate(ekf, innovation * innovation, s, noise)) {
    note_rejection(ekf, noise);
    return false;
  }
  apply_scalar(ekf, h, innovation, r);
  note_acceptance(ekf);
  return true;
}

bool ekf_update_line(PoseEkf& ekf, const Point2& foot, const EkfNoise& noise) {
  const float r = noise.line_sigma * noise.line_sigma;
  int8_t best = -1;
  float best_distance = ekf.ungated_left ? 1e30f : noise.gate;
  const float c = cosf(ekf.mean.theta), s = sinf(ekf.mean.theta);
  for (uint8_t i = 0; i < kFieldLineCount; ++i) {
    const FieldLine line = field_line(i);
    Point2 expected;
    if (!line_foot(ekf.mean, c, s, line, expected)) continue;
    const float ix = foot.x - expected.x, iy = foot.y - expected.y;
    // Cheap first: a line more than kLineSearchMetres from where it should
    // be is another one (this skips the covariance for most of the 11).
    if (ix * ix + iy * iy > kLineSearchMetres * kLineSearchMetres) continue;
    float hx[3], hy[3];
    line_jacobian(ekf.mean, c, s, line, hx, hy);
    // The innovation's 2x2 covariance S and its Mahalanobis distance.
    const float sxx = quad(ekf.cov, hx) + r, syy = quad(ekf.cov, hy) + r, sxy = cross(ekf.cov, hx, hy);
    const float det = sxx * syy - sxy * sxy;
    if (det <= 0) continue;
    const float distance = (syy * ix * ix - 2 * sxy * ix * iy + sxx * iy * iy) / det;
    if (distance < best_distance) {
      best_distance = distance;
      best = static_cast<int8_t>(i);
    }
  }
  if (best < 0) {
    note_rejection(ekf, noise);
    return false;
  }
  if (ekf.ungated_left) --ekf.ungated_left;
  // The two coordinates one after the other, each relinearised.
  const FieldLine line = field_line(static_cast<uint8_t>(best));
  for (uint8_t axis = 0; axis < 2; ++axis) {
    const float ca = cosf(ekf.mean.theta), sa = sinf(ekf.mean.theta);
    Point2 expected;
    line_foot(ekf.mean, ca, sa, line, expected);
    float hx[3], hy[3];
    line_jacobian(ekf.mean, ca, sa, line, hx, hy);
    if (axis == 0) apply_scalar(ekf, hx, foot.x - expected.x, r);
    else apply_scalar(ekf, hy, foot.y - expected.y, r);
  }
  note_acceptance(ekf);
  return true;
}

}  // namespace world
