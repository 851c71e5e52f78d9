// The simulated camera (host/world/camera.hpp): the pinhole and fish-eye
// projections, the rendered field against its analytic projection, the
// ball, the goals and the noise through vision_fw's LUT and region growing.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "host/vision/frame_regions.hpp"
#include "host/world/camera.hpp"
#include "host/world/physics.hpp"
#include "host/world/robot_camera.hpp"
#include "support/image.hpp"
#include "support/lut_builder.hpp"
#include "vision_fw/colour_lut.hpp"

namespace {

using namespace host::world;
using host::vision::frame_regions;
using vision_fw::RegionResult;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kHeight = 0.57;  // the 2009 robot's camera above the carpet (robot_model.cpp)

// A LUT from boxes of +-24 around each class's nominal YCrCb (the
// calibration a team would make of this camera's colours).
std::unique_ptr<vision_fw::Lut> nominal_lut() {
  auto box = [](uint8_t object) {
    Rgb c = nominal_rgb(object);
    test_image::YCrCb p = test_image::ycrcb_of_rgb(c.r, c.g, c.b);
    auto lo = [](int v) { return static_cast<uint8_t>(v - 24 < 0 ? 0 : v - 24); };
    auto hi = [](int v) { return static_cast<uint8_t>(v + 24 > 255 ? 255 : v + 24); };
    return test_lut::ColourBox{object, lo(p.y), hi(p.y), lo(p.cr), hi(p.cr), lo(p.cb), hi(p.cb)};
  };
  return std::make_unique<vision_fw::Lut>(test_lut::build_lut({box(vision_fw::kOrange), box(vision_fw::kYellow),
                                                               box(vision_fw::kBlue), box(vision_fw::kGreen),
                                                               box(vision_fw::kWhite)}));
}

std::vector<RegionResult> of_object(const std::vector<RegionResult>& all, uint8_t object) {
  std::vector<RegionResult> out;
  for (const RegionResult& r : all)
    if (r.object == object) out.push_back(r);
  return out;
}

// The rows of column u whose true class is `object`, as runs [first, last].
std::vector<std::pair<int, int>> column_runs(const CameraFrame& f, int u, uint8_t object) {
  std::vector<std::pair<int, int>> runs;
  for (int v = 0; v < f.height; ++v) {
    if (f.class_at(u, v) != object) continue;
    if (!runs.empty() && runs.back().second == v - 1)
      runs.back().second = v;
    else
      runs.push_back({v, v});
  }
  return runs;
}

TEST(Camera, Intrinsics) {
  EXPECT_NEAR(pinhole_camera().focal_px(), 80.0 / std::tan(32 * kDeg), 1e-12);  // 128.0 px
  EXPECT_NEAR(pinhole_camera().focal_px(), 128.0, 0.05);
  EXPECT_NEAR(fisheye_camera().focal_px(), 80.0 / (80 * kDeg), 1e-12);  // 57.3 px
  EXPECT_DOUBLE_EQ(pinhole_camera().cx(), 80.0);
  EXPECT_DOUBLE_EQ(pinhole_camera().cy(), 60.0);
}

TEST(Camera, ProjectInvertsPixelRayForBothLenses) {
  CameraPose pose = camera_looking(0.3, -0.2, kHeight, 0.4, 20 * kDeg);
  for (CameraIntrinsics k : {pinhole_camera(), fisheye_camera()}) {
    for (double u : {0.5, 40.0, 80.0, 123.25, 159.5})
      for (double v : {0.5, 30.0, 60.0, 101.0, 119.5}) {
        double ray[3];
        if (!pixel_ray(k, u, v, ray)) continue;
        EXPECT_NEAR(ray[0] * ray[0] + ray[1] * ray[1] + ray[2] * ray[2], 1.0, 1e-12);
        const double* r = pose.rotation;
        double point[3];
        for (int i = 0; i < 3; ++i)
          point[i] = pose.position[i] + 2.0 * (r[3 * i] * ray[0] + r[3 * i + 1] * ray[1] + r[3 * i + 2] * ray[2]);
        double pu, pv;
        ASSERT_TRUE(project(k, pose, point, pu, pv));
        EXPECT_NEAR(pu, u, 1e-9);
        EXPECT_NEAR(pv, v, 1e-9);
      }
  }
  // The fish-eye's corner (100 px from the centre) is outside its 90 px image circle.
  double ray[3];
  EXPECT_FALSE(pixel_ray(fisheye_camera(), 0, 0, ray));
  EXPECT_TRUE(pixel_ray(fisheye_camera(), 0, 60, ray));
}

// The horizon of a camera pitched down by p lies f tan(p) above the centre.
TEST(Camera, HorizonRowIsWherePinholeMathPutsIt) {
  CameraIntrinsics k = pinhole_camera();
  CameraScene scene;
  scene.geometry.carpet_margin = 1e5;  // the carpet to the horizon
  for (double pitch_deg : {2.0, 10.0, 20.0}) {
    CameraFrame f = render_truth(k, camera_looking(-1.0, 0.0, kHeight, 0.0, pitch_deg * kDeg), scene);
    double horizon = k.cy() - k.focal_px() * std::tan(pitch_deg * kDeg);
    for (int u : {5, 80, 150}) {
      int first_green = -1;
      for (int v = 0; v < f.height && first_green < 0; ++v)
        if (f.class_at(u, v) == vision_fw::kGreen) first_green = v;
      ASSERT_GE(first_green, 0);
      // The first row whose centre looks below the horizon.
      EXPECT_NEAR(first_green + 0.5, horizon, 1.0) << "pitch " << pitch_deg << " column " << u;
      for (int v = 0; v < first_green; ++v) EXPECT_NE(f.class_at(u, v), vision_fw::kGreen);
    }
  }
}

// The centre line (x = 0) and the far point of the centre circle (0.6, 0)
// seen from 1 m behind the centre spot at 0.57 m, 20 deg down: each a
// white band in the centre column whose middle lies within 1 px of the
// analytic v = cy + f tan(atan(h / d) - pitch).
TEST(Camera, FieldLinesLandOnTheirAnalyticProjection) {
  CameraIntrinsics k = pinhole_camera();
  CameraPose pose = camera_looking(-1.0, 0.0, kHeight, 0.0, 20 * kDeg);
  CameraScene scene;
  scene.ball[1] = -1.5;  // not in front of the circle
  CameraFrame f = render_truth(k, pose, scene);
  std::vector<std::pair<int, int>> white = column_runs(f, 80, vision_fw::kWhite);
  for (double x : {0.0, 0.6}) {
    double analytic = k.cy() + k.focal_px() * std::tan(std::atan(kHeight / (x + 1.0)) - 20 * kDeg);
    double point[3] = {x, 0.0, 0.0}, u, v;
    ASSERT_TRUE(project(k, pose, point, u, v));
    EXPECT_NEAR(v, analytic, 1e-9);
    EXPECT_NEAR(u, 80.0, 1e-9);
    bool found = false;
    for (auto run : white) {
      double middle = (run.first + run.second + 1) / 2.0;
      if (std::fabs(middle - analytic) <= 1.0) found = true;
    }
    EXPECT_TRUE(found) << "x " << x << " analytic v " << analytic;

  }
  // The line's 5 cm: its two edges project 2.5 and 2.0 px apart at these distances.
  double near_edge[3] = {-0.025, 0, 0}, far_edge[3] = {0.025, 0, 0}, u0, v0, u1, v1;
  project(k, pose, near_edge, u0, v0);
  project(k, pose, far_edge, u1, v1);
  int rows = 0;
  for (auto run : white)
    if (run.first <= v0 && run.second + 1 >= v1) rows = run.second - run.first + 1;
  EXPECT_NEAR(rows, v0 - v1, 1.0);
}

// Ball 1 m ahead of a camera at 0.57 m looking 20 deg down: one orange
// region through the LUT and region growing, centroid within 2 px of the
// ball centre's projection, pixels within 25 % of the projected silhouette.
TEST(Camera, BallFoundByRegionGrowing) {
  CameraIntrinsics k = pinhole_camera();
  CameraPose pose = camera_looking(0.0, 0.0, kHeight, 0.0, 20 * kDeg);
  CameraScene scene;
  const double r = scene.geometry.ball_diameter / 2;
  scene.ball[0] = 1.0, scene.ball[1] = 0.0, scene.ball[2] = r;
  double u, v;
  ASSERT_TRUE(project(k, pose, scene.ball, u, v));
  // The silhouette of a sphere: an ellipse; the cone of half-angle a about a
  // direction b off the optical axis has semi-axes f sin a cos a / (cos^2 b -
  // sin^2 a) and f sin a / sqrt(cos^2 b - sin^2 a).
  double d[3], c = 0, dist = 0;
  for (int i = 0; i < 3; ++i) d[i] = scene.ball[i] - pose.position[i], dist += d[i] * d[i];
  dist = std::sqrt(dist);
  for (int i = 0; i < 3; ++i) c += pose.rotation[3 * i] * d[i] / dist;  // cos b
  double sa = r / dist, ca = std::sqrt(1 - sa * sa), f = k.focal_px(), q = c * c - sa * sa;
  double area = kPi * (f * sa * ca / q) * (f * sa / std::sqrt(q));
  std::printf("ball at (%.2f, %.2f) px, silhouette %.1f px^2\n", u, v, area);

  auto lut = nominal_lut();
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    CameraFrame frame = render(k, pose, scene, CameraNoise{seed, 2.0, 2.0});
    std::vector<RegionResult> balls = of_object(frame_regions(frame, *lut), vision_fw::kOrange);
    ASSERT_EQ(balls.size(), 1u) << "seed " << seed;
    if (seed == 1)
      std::printf("orange region: %u px, centroid (%u, %u)\n", balls[0].pixels, balls[0].centroid_x, balls[0].centroid_y);
    // The centroid is in pixel indices; pixel x's centre is x + 0.5.
    EXPECT_NEAR(balls[0].centroid_x + 0.5, u, 2.0) << "seed " << seed;
    EXPECT_NEAR(balls[0].centroid_y + 0.5, v, 2.0) << "seed " << seed;
    EXPECT_NEAR(balls[0].pixels, area, 0.25 * area) << "seed " << seed;
  }
  CameraFrame frame = render_truth(k, pose, scene);
  // The true classes hold the silhouette within 10 %.
  int truth = 0;
  for (uint8_t t : frame.truth) truth += t == vision_fw::kOrange;
  EXPECT_NEAR(truth, area, 0.10 * area);
}

int pixels_in_half(const std::vector<RegionResult>& regions, bool right) {
  int n = 0;
  for (const RegionResult& r : regions)
    if ((r.centroid_x >= 80) == right) n += r.pixels;
  return n;
}

// From the centre spot, turned 20 deg left of the goal: facing +x the
// yellow goal lies in the image's right half, and facing -x (turned the
// same) the blue one does and no yellow is seen.
TEST(Camera, GoalsFromTheCentreSpot) {
  CameraIntrinsics k = pinhole_camera();
  auto lut = nominal_lut();
  CameraScene scene;
  scene.ball[0] = 0.5, scene.ball[1] = -1.5;  // out of view
  struct Case {
    double yaw;
    uint8_t seen, unseen;
  };
  for (Case c : {Case{20 * kDeg, vision_fw::kYellow, vision_fw::kBlue},
                 Case{kPi + 20 * kDeg, vision_fw::kBlue, vision_fw::kYellow}}) {
    CameraFrame frame = render(k, camera_looking(0.0, 0.0, kHeight, c.yaw, 10 * kDeg), scene, CameraNoise{3});
    std::vector<RegionResult> all = frame_regions(frame, *lut, 4);
    std::vector<RegionResult> seen = of_object(all, c.seen);
    ASSERT_FALSE(seen.empty());
    EXPECT_GT(pixels_in_half(seen, true), 300);
    EXPECT_EQ(pixels_in_half(seen, false), 0);
    for (const RegionResult& r : seen) EXPECT_GE(r.x_min, 80);
    EXPECT_TRUE(of_object(all, c.unseen).empty());
    int truth_left = 0;
    for (int v = 0; v < frame.height; ++v)
      for (int u = 0; u < 80; ++u) truth_left += frame.class_at(u, v) == c.seen;
    EXPECT_EQ(truth_left, 0);
  }
  // Straight at the yellow goal: posts and crossbar one region across the
  // centre column and centred on it, the back wall (seen between the posts
  // over green, under grey) another inside it.
  CameraFrame frame = render(k, camera_looking(0.0, 0.0, kHeight, 0.0, 10 * kDeg), scene, CameraNoise{3});
  std::vector<RegionResult> yellow = of_object(frame_regions(frame, *lut, 4), vision_fw::kYellow);
  ASSERT_FALSE(yellow.empty());
  ASSERT_EQ(yellow.size(), 2u);
  const RegionResult& frame_region = yellow[0].x_max - yellow[0].x_min > yellow[1].x_max - yellow[1].x_min ? yellow[0] : yellow[1];
  const RegionResult& wall = &frame_region == &yellow[0] ? yellow[1] : yellow[0];
  for (const RegionResult* r : {&frame_region, &wall}) {
    std::printf("yellow %u px at (%u, %u), x %u..%u, y %u..%u\n", r->pixels, r->centroid_x, r->centroid_y, r->x_min,
                r->x_max, r->y_min, r->y_max);
    EXPECT_NEAR(r->centroid_x + 0.5, 80.0, 1.5);
    EXPECT_GT(r->pixels, 300);
  }
  // Widest at the crossbar's top front corners (3.0, +-0.85, 1.0): u = 42.2 and 117.8.
  double left[3] = {3.0, 0.85, 1.0}, right[3] = {3.0, -0.85, 1.0}, u0, u1, v;
  ASSERT_TRUE(project(k, camera_looking(0.0, 0.0, kHeight, 0.0, 10 * kDeg), left, u0, v));
  ASSERT_TRUE(project(k, camera_looking(0.0, 0.0, kHeight, 0.0, 10 * kDeg), right, u1, v));
  EXPECT_NEAR(u0, 80 - k.focal_px() * 0.85 / (3.0 * std::cos(10 * kDeg) - 0.43 * std::sin(10 * kDeg)), 1e-9);
  EXPECT_NEAR(frame_region.x_min, u0, 1.0);
  EXPECT_NEAR(frame_region.x_max + 1, u1, 1.0);
  EXPECT_GT(wall.x_min, frame_region.x_min);
  EXPECT_LT(wall.x_max, frame_region.x_max);
}

TEST(Camera, PolesHaveThreeSegments) {
  // Facing the +y pole (yellow-blue-yellow from the bottom) from 1.5 m, level.
  CameraIntrinsics k = pinhole_camera();
  CameraScene scene;
  CameraFrame f = render_truth(k, camera_looking(0.0, 0.8, 0.3, kPi / 2, 0.0), scene);
  std::vector<uint8_t> column;
  for (int v = f.height - 1; v >= 0; --v) {
    uint8_t c = f.class_at(80, v);
    if ((c == vision_fw::kYellow || c == vision_fw::kBlue) && (column.empty() || column.back() != c)) column.push_back(c);
  }
  EXPECT_EQ(column, (std::vector<uint8_t>{vision_fw::kYellow, vision_fw::kBlue, vision_fw::kYellow}));
  // Each segment 0.2 m: from 1.5 m, 128 x 0.2 / 1.5 = 17 px tall (the middle one).
  auto blue = column_runs(f, 80, vision_fw::kBlue);
  ASSERT_EQ(blue.size(), 1u);
  double top[3] = {0, 2.3 - 0.1, 0.4}, bottom[3] = {0, 2.3 - 0.1, 0.2}, u, v0, v1;
  project(k, camera_looking(0.0, 0.8, 0.3, kPi / 2, 0.0), top, u, v0);
  project(k, camera_looking(0.0, 0.8, 0.3, kPi / 2, 0.0), bottom, u, v1);
  EXPECT_NEAR(blue[0].first, v0, 1.0);
  EXPECT_NEAR(blue[0].second + 1, v1, 1.0);
}

TEST(Camera, NoiseIsSeeded) {
  CameraIntrinsics k = pinhole_camera();
  CameraPose pose = camera_looking(-1.0, 0.0, kHeight, 0.0, 20 * kDeg);
  CameraScene scene;
  CameraFrame a = render(k, pose, scene, CameraNoise{7, 2.0, 2.0});
  CameraFrame b = render(k, pose, scene, CameraNoise{7, 2.0, 2.0});
  CameraFrame c = render(k, pose, scene, CameraNoise{8, 2.0, 2.0});
  CameraFrame clean = render(k, pose, scene, CameraNoise{7, 0.0, 0.0});
  ASSERT_EQ(a.stream.size(), 2u * 160 * 120);
  EXPECT_EQ(a.stream, b.stream);
  int differ = 0, noisy = 0;
  for (size_t i = 0; i < a.stream.size(); ++i) differ += a.stream[i] != c.stream[i], noisy += a.stream[i] != clean.stream[i];
  EXPECT_GT(differ, 1000);
  // sigma 2 on 16-wide nibbles moves some 10-20 % of the samples, never most.
  EXPECT_GT(noisy, 0.05 * a.stream.size());
  EXPECT_LT(noisy, 0.40 * a.stream.size());
  for (uint8_t n : a.stream) ASSERT_LE(n, 15);
  // Without noise a pixel pair of one class carries its nominal nibbles.
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; u += 2) {
      size_t i = static_cast<size_t>(v) * 160 + u;
      if (clean.truth[i] != clean.truth[i + 1]) continue;
      EXPECT_EQ(clean.code_at(u, v), vision_fw::colour_code_of_bytes(clean.y[i], clean.cr[i], clean.cb[i]));
      EXPECT_EQ(clean.code_at(u + 1, v), clean.code_at(u, v));
    }
}

TEST(Camera, NominalColoursAreBt601) {
  for (uint8_t object = 0; object < vision_fw::kColourCount; ++object) {
    Rgb c = nominal_rgb(object);
    test_image::YCrCb p = test_image::ycrcb_of_rgb(c.r, c.g, c.b);
    // The classes the built-in LUT gives the field's nominal colours.
    if (object >= vision_fw::kOrange && object <= vision_fw::kBlack) {
      EXPECT_EQ(vision_fw::default_class(p.y >> 4, p.cr >> 4, p.cb >> 4), object) << int(object);
    }
  }
  CameraFrame f = render_truth(pinhole_camera(), camera_looking(-1.0, 0.0, kHeight, 0.0, 20 * kDeg), CameraScene{});
  for (size_t i = 0; i < f.truth.size(); ++i) {
    Rgb c = nominal_rgb(f.truth[i]);
    test_image::YCrCb p = test_image::ycrcb_of_rgb(c.r, c.g, c.b);
    ASSERT_EQ(f.y[i], p.y);
    ASSERT_EQ(f.cr[i], p.cr);
    ASSERT_EQ(f.cb[i], p.cb);
  }
}

TEST(Camera, FisheyeSeesWiderAndBlackCorners) {
  CameraPose pose = camera_looking(-1.0, 0.0, kHeight, 0.0, 20 * kDeg);
  CameraFrame f = render_truth(fisheye_camera(), pose, CameraScene{});
  EXPECT_EQ(f.class_at(0, 0), vision_fw::kBlack);
  EXPECT_EQ(f.class_at(159, 119), vision_fw::kBlack);
  EXPECT_NE(f.class_at(80, 60), vision_fw::kBlack);
  // The centre line's middle at the same analytic angle, r = f theta.
  double theta = std::atan(kHeight / 1.0) - 20 * kDeg, v = 60 + fisheye_camera().focal_px() * theta;
  bool found = false;
  for (auto run : column_runs(f, 80, vision_fw::kWhite))
    if (std::fabs((run.first + run.second + 1) / 2.0 - v) <= 1.0) found = true;
  EXPECT_TRUE(found) << v;
}

TEST(Camera, PoseOfARobotsHead) {
  RobotModel model = fumanoid2009();
  Vec3 offset = camera_offset_in_head(model);
  EXPECT_NEAR(offset.x, 0.03, 1e-12);
  EXPECT_NEAR(offset.z, 0.005, 1e-12);
  // A head turned 90 deg left at (1, 2, 0.565): the camera 3 cm to its +y.
  Pose head{{1.0, 2.0, 0.565}, {0, -1, 0, 1, 0, 0, 0, 0, 1}};
  CameraPose p = camera_pose_of(head, offset);
  EXPECT_NEAR(p.position[0], 1.0, 1e-12);
  EXPECT_NEAR(p.position[1], 2.03, 1e-12);
  EXPECT_NEAR(p.position[2], 0.57, 1e-12);
  // A robot standing in ODE at (1, 2) facing +y: the camera where the model says.
  Physics physics(1);
  Robot robot(physics, model, 1.0, 2.0, kPi / 2);
  CameraPose q = camera_pose_of(robot);
  EXPECT_NEAR(q.position[0], 1.0, 1e-9);
  EXPECT_NEAR(q.position[1], 2.0 + model.camera.x, 1e-9);
  EXPECT_NEAR(q.position[2], model.camera.z, 1e-9);
  EXPECT_NEAR(q.rotation[3], 1.0, 1e-9);  // its optical axis (column 0) along +y
}

TEST(Camera, RenderTime) {
  CameraPose pose = camera_looking(-1.0, 0.0, kHeight, 0.0, 20 * kDeg);
  auto start = std::chrono::steady_clock::now();
  const int kFrames = 5;
  for (int i = 0; i < kFrames; ++i) render(pinhole_camera(), pose, CameraScene{}, CameraNoise{uint32_t(i)});
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / kFrames;
  std::printf("render: %.2f ms a frame (ASan build)\n", ms);
  EXPECT_LT(ms, 1000.0);
}

// Another robot's body (robot_sim --match): an oriented box in its class.
// A box 1 m ahead turned 45 degrees about z covers the centre pixel; its
// projected width is that of the turned square's diagonal, not its side;
// behind the camera it is not seen, and it hides the ball behind it.
TEST(Camera, ARobotsBoxIsSeenInItsColourTurnedAsItStands) {
  CameraIntrinsics k = pinhole_camera();
  CameraPose pose = camera_looking(0.0, 0.0, 0.3, 0.0, 0.0);
  CameraScene scene;
  scene.ball[0] = 1.5, scene.ball[1] = 0.0, scene.ball[2] = 0.0325;
  const double c = std::cos(kPi / 4), s = std::sin(kPi / 4);
  SceneBox box{{1.0, 0.0, 0.3}, {c, -s, 0, s, c, 0, 0, 0, 1}, {0.1, 0.1, 0.2}, vision_fw::kCyan, 0};
  scene.boxes.push_back(box);
  CameraFrame f = render_truth(k, pose, scene);
  EXPECT_EQ(f.class_at(80, 60), vision_fw::kCyan);
  int row = 0;
  for (int u = 0; u < k.width; ++u) row += f.class_at(u, 60) == vision_fw::kCyan;
  // The diagonal, 0.283 m, at 0.859-1 m: about 128 px * 0.283 / 0.9 = 40 px (the side alone: 28).
  EXPECT_GT(row, 34);
  EXPECT_LT(row, 48);
  int orange = 0;
  for (uint8_t v : f.truth) orange += v == vision_fw::kOrange;
  EXPECT_EQ(orange, 0) << "the ball is behind the box";
  scene.boxes[0].centre[0] = -1.0;
  f = render_truth(k, pose, scene);
  for (uint8_t v : f.truth) EXPECT_NE(v, vision_fw::kCyan);
}

}  // namespace
