// The simulated camera's motion blur (host/world/camera_blur.hpp): no
// exposure or no motion is today's render bit for bit; a moving ball
// smears along its track by its image speed x the exposure, centred on the
// mid-exposure position; a fast pan smears the lines' edges into mixed
// colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "host/world/camera.hpp"
#include "host/world/camera_blur.hpp"
#include "vision_fw/colour_lut.hpp"

namespace {

using namespace host::world;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kHeight = 0.57;  // the 2009 robot's camera above the carpet

void expect_same_frame(const CameraFrame& a, const CameraFrame& b) {
  EXPECT_EQ(a.truth, b.truth);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.cr, b.cr);
  EXPECT_EQ(a.cb, b.cb);
  EXPECT_EQ(a.stream, b.stream);
}

// The nominal Cr of a class (camera.cpp's BT.601 colours).
int nominal_cr(uint8_t object) {
  const Rgb c = nominal_rgb(object);
  return static_cast<int>(std::lround(128 + (112.0 * c.r - 93.786 * c.g - 18.214 * c.b) / 255));
}

// Where the ball touches the frame, within 20 px of (u, v) (carpet all
// around it): every pixel whose Cr is off the carpet's (orange's Cr is 200,
// green's 87), and its share of orange, (cr - green) / (orange - green):
// the bounding box and the share-weighted centroid.
struct Smear {
  int u_min = 1000, u_max = -1, v_min = 1000, v_max = -1;
  double cu = 0, cv = 0, weight = 0;
};
Smear ball_smear(const CameraFrame& f, double around_u, double around_v) {
  const int green = nominal_cr(vision_fw::kGreen), orange = nominal_cr(vision_fw::kOrange);
  Smear s;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const int cr = f.cr[static_cast<size_t>(v) * f.width + u];
      if (cr <= green || std::fabs(u + 0.5 - around_u) > 20 || std::fabs(v + 0.5 - around_v) > 20) continue;
      const double share = double(cr - green) / (orange - green);
      s.u_min = std::min(s.u_min, u), s.u_max = std::max(s.u_max, u);
      s.v_min = std::min(s.v_min, v), s.v_max = std::max(s.v_max, v);
      s.cu += share * (u + 0.5), s.cv += share * (v + 0.5), s.weight += share;
    }
  s.cu /= s.weight, s.cv /= s.weight;
  return s;
}

TEST(CameraBlur, ExposureZeroIsTodaysRender) {
  const CameraIntrinsics k = pinhole_camera();
  const CameraPose pose = camera_looking(-1.0, 0.2, kHeight, 5 * kDeg, 20 * kDeg);
  CameraScene scene;
  scene.ball[0] = 0.1;
  CameraExposure exposure;  // time 0, however fast things move
  exposure.camera.angular[2] = 5.0;
  exposure.camera.linear[0] = 0.3;
  exposure.ball_velocity[1] = 2.0;
  CameraNoise noise;
  noise.seed = 7;
  expect_same_frame(render_exposed(k, pose, scene, exposure, noise), render(k, pose, scene, noise));
  EXPECT_EQ(exposure_samples(k, pose, scene, exposure), 1);
}

TEST(CameraBlur, StillCameraAndSceneRenderAsWithoutBlur) {
  CameraScene scene;
  CameraNoise noise;
  noise.seed = 3;
  for (const CameraIntrinsics& k : {pinhole_camera(), fisheye_camera()}) {
    const CameraPose pose = camera_looking(-0.5, -0.3, kHeight, 10 * kDeg, 25 * kDeg);
    CameraExposure exposure;
    exposure.time_s = kDefaultExposureS;
    EXPECT_EQ(exposure_samples(k, pose, scene, exposure), 1);  // nothing moves: one render
    const CameraFrame still = render(k, pose, scene, noise);
    expect_same_frame(render_exposed(k, pose, scene, exposure, noise), still);
    exposure.samples = 8;  // eight equal sub-renders average to themselves
    expect_same_frame(render_exposed(k, pose, scene, exposure, noise), still);
  }
}

TEST(CameraBlur, PoseAtPansAndMoves) {
  const CameraPose pose = camera_looking(0.1, 0.2, kHeight, 30 * kDeg, 20 * kDeg);
  CameraVelocity velocity;
  velocity.angular[2] = 4.0;  // a pan about the world's z
  velocity.linear[0] = 0.5;
  const CameraPose later = pose_at(pose, velocity, -0.01);
  const CameraPose expected = camera_looking(0.1 - 0.005, 0.2, kHeight, 30 * kDeg - 0.04, 20 * kDeg);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(later.position[i], expected.position[i], 1e-12);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(later.rotation[i], expected.rotation[i], 1e-12) << i;
  const CameraPose same = pose_at(pose, CameraVelocity{}, -0.01);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(same.rotation[i], pose.rotation[i]);
}

// The ball rolls left across the view at 3 m/s (a kick's speed) 1.1 m from
// a still camera, 20 ms of exposure: 6 cm, some 6.8 px of track. Its smear
// is the still ball's extent plus the span of the sub-renders, (N - 1) / N
// of the track (the N midpoints of the exposure's slices), within 1.5 px
// (each end of a ray-per-pixel box is within a pixel of the true outline);
// across the motion it stays as tall. Its orange-weighted centroid sits on
// the mid-exposure ball's projection within 0.3 px; the ball at the
// exposure's end is half the track (3.4 px) away.
TEST(CameraBlur, MovingBallSmearsAlongItsTrack) {
  const CameraIntrinsics k = pinhole_camera();
  const CameraPose pose = camera_looking(0, 0, kHeight, 0, 20 * kDeg);
  const double T = 0.020, speed = 3.0;
  CameraScene mid;
  mid.ball[0] = 1.0, mid.ball[1] = 0.0;
  CameraScene end = mid;
  end.ball[1] = speed * T / 2;  // +y: the image's left
  CameraScene start = mid;
  start.ball[1] = -speed * T / 2;
  CameraExposure exposure;
  exposure.time_s = T;
  exposure.ball_velocity[1] = speed;
  CameraNoise quiet{1, 0.0, 0.0};

  double u0, v0, u1, v1, um, vm;
  ASSERT_TRUE(project(k, pose, start.ball, u0, v0));
  ASSERT_TRUE(project(k, pose, end.ball, u1, v1));
  ASSERT_TRUE(project(k, pose, mid.ball, um, vm));
  const double track = u0 - u1;
  EXPECT_NEAR(track, 6.8, 0.2);  // f 0.06 m / 1.12 m depth
  EXPECT_NEAR(v0, v1, 1e-9);
  const int n = exposure_samples(k, pose, end, exposure);
  EXPECT_EQ(n, 4);  // ceil(6.8 px / 2 px a sub-render)

  const Smear still = ball_smear(render(k, pose, mid, quiet), um, vm);
  const Smear blurred = ball_smear(render_exposed(k, pose, end, exposure, quiet), um, vm);
  const double grown = (blurred.u_max - blurred.u_min) - (still.u_max - still.u_min);
  std::printf("ball: track %.2f px, %d sub-renders, width %d -> %d px, centroid %.2f (mid %.2f)\n", track, n,
              still.u_max - still.u_min + 1, blurred.u_max - blurred.u_min + 1, blurred.cu, um);
  EXPECT_NEAR(grown, track * (n - 1) / n, 1.5);
  EXPECT_EQ(blurred.v_max - blurred.v_min, still.v_max - still.v_min);
  EXPECT_NEAR(blurred.cu, um, 0.3);
  EXPECT_NEAR(blurred.cv, vm, 0.3);
  // The same share of orange over the frame: the exposure's mean keeps the ball's light.
  EXPECT_NEAR(blurred.weight, still.weight, 0.1 * still.weight);
  const Smear at_end = ball_smear(render(k, pose, end, quiet), um, vm);
  EXPECT_GT(std::fabs(at_end.cu - um), 2.5);
}

// A pan of 4 rad/s (the neck's RX-28 turns at up to 6) over the default
// 15 ms, looking along the centre line from 1 m before the centre spot, 30
// deg down: the line, 5.6 px wide in the middle row, moves 6.7 px. Still,
// every pixel carries its class's nominal colour (no anti-aliasing); panned,
// the line's band in that row is a ramp of mixed white and green as wide as
// the line plus the sub-renders' span (within 1.5 px), nearly no pixel of
// it pure white.
TEST(CameraBlur, FastPanBlursTheLinesEdges) {
  const CameraIntrinsics k = pinhole_camera();
  const CameraPose pose = camera_looking(0, -1.0, kHeight, 90 * kDeg, 30 * kDeg);
  CameraScene scene;
  scene.ball[0] = 2.5;  // out of the view
  CameraExposure exposure;
  exposure.time_s = kDefaultExposureS;
  exposure.camera.angular[2] = 4.0;
  CameraNoise quiet{1, 0.0, 0.0};
  const int row = 60;
  const int green = 98, white = 222;  // the nominal Y (docs/camera.md's table)

  // Where the optical axis meets the carpet (on the centre line), at the
  // exposure's start and end.
  const double ahead = kHeight / std::tan(30 * kDeg);
  const double on_line[3] = {0, -1.0 + ahead, 0};
  double us, vs, ue, ve;
  ASSERT_TRUE(project(k, pose_at(pose, exposure.camera, -exposure.time_s), on_line, us, vs));
  ASSERT_TRUE(project(k, pose, on_line, ue, ve));
  const double track = std::fabs(ue - us);
  EXPECT_NEAR(track, 128 * 4.0 * std::cos(30 * kDeg) * 0.015, 0.2);  // f w cos(pitch) T
  const int n = exposure_samples(k, pose, scene, exposure);
  EXPECT_EQ(n, 4);  // the cap

  auto band = [&](const CameraFrame& f, int& mixed, int& pure) {
    int lo = 1000, hi = -1;
    mixed = pure = 0;
    for (int u = 40; u < 120; ++u) {
      const int y = f.y[static_cast<size_t>(row) * f.width + u];
      if (y == green) continue;
      lo = std::min(lo, u), hi = std::max(hi, u);
      if (y == white) ++pure;
      else if (y > green && y < white) ++mixed;
    }
    return hi - lo + 1;
  };
  int mixed = 0, pure = 0;
  const int still_width = band(render(k, pose, scene, quiet), mixed, pure);
  EXPECT_EQ(mixed, 0);
  EXPECT_NEAR(still_width, 5.6, 1.0);
  const int blurred_width = band(render_exposed(k, pose, scene, exposure, quiet), mixed, pure);
  std::printf("pan: track %.2f px, %d sub-renders, line %d -> %d px, %d mixed\n", track, n, still_width,
              blurred_width, mixed);
  EXPECT_NEAR(blurred_width - still_width, track * (n - 1) / n, 1.5);
  // Pure white only where every sub-render saw the line: the still width
  // less the sub-renders' span, within a pixel (here 6 - 5 px: at most 2).
  const double span = track * (n - 1) / n;
  EXPECT_LE(pure, std::max(0.0, still_width - span) + 1.0);
  EXPECT_EQ(mixed + pure, blurred_width);
  EXPECT_GE(mixed, blurred_width - 2);
}

// The adaptive count: one sub-render per 2 px of motion, capped at 4 (or as set).
TEST(CameraBlur, SamplesFollowThePixelMotion) {
  const CameraIntrinsics k = pinhole_camera();
  const CameraPose pose = camera_looking(0, 0, kHeight, 0, 20 * kDeg);
  CameraScene scene;
  scene.ball[0] = -2.0;  // behind: the camera's own motion alone
  CameraExposure exposure;
  exposure.time_s = 0.010;
  exposure.camera.angular[1] = 1.0;  // a nod about the world's y (the camera's left): a tilt
  // f |w| T = 128 x 1 x 0.01 = 1.28 px: 1 sub-render; 3 rad/s: 3.84 px, 2;
  // 10 rad/s: 12.8 px, the cap of 4, or 7 with a cap of 8, or 13 at 1 px a step.
  EXPECT_NEAR(exposure_motion_px(k, pose, scene, exposure), k.focal_px() * 1.0 * 0.010, 1e-9);
  EXPECT_EQ(exposure_samples(k, pose, scene, exposure), 1);
  exposure.camera.angular[1] = 3.0;
  EXPECT_EQ(exposure_samples(k, pose, scene, exposure), 2);
  exposure.camera.angular[1] = 10.0;
  EXPECT_EQ(exposure_samples(k, pose, scene, exposure), 4);
  exposure.max_samples = 8;
  EXPECT_EQ(exposure_samples(k, pose, scene, exposure), 7);
  exposure.max_samples = 20, exposure.step_px = 1.0;
  EXPECT_EQ(exposure_samples(k, pose, scene, exposure), 13);
  // A ball beside the camera's plane (its projection far off the frame) adds nothing.
  exposure.camera.angular[1] = 0;
  scene.ball[0] = 0.001, scene.ball[1] = 0.5, scene.ball[2] = kHeight;
  exposure.ball_velocity[0] = 1.0;
  EXPECT_EQ(exposure_motion_px(k, pose, scene, exposure), 0.0);
}

}  // namespace
