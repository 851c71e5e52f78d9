// The CM5's world model (cm5_os/world): blobs into field objects, the pose
// EKF, team mates and the ball; and the comparison with the host's particle
// filter (host/localization) on the same simulated runs.
#include <gtest/gtest.h>

#include <cmath>

#include "cm5_os/world/world_model.hpp"
#include "host/localization/localization_run.hpp"
#include "host/localization/particle_filter.hpp"
#include "vision_fw/colour_lut.hpp"

namespace {

using vision_fw::RegionResult;
using ::world::Point2;
using ::world::Pose2;

RegionResult region(uint8_t object, uint8_t x_min, uint8_t x_max, uint8_t y_min, uint8_t y_max) {
  RegionResult r{};
  r.object = object;
  r.x_min = x_min, r.x_max = x_max, r.y_min = y_min, r.y_max = y_max;
  r.pixels = uint16_t((x_max - x_min + 1) * (y_max - y_min + 1));
  r.centroid_x = uint8_t((x_min + x_max) / 2);
  r.centroid_y = uint8_t((y_min + y_max) / 2);
  return r;
}

double deg(double rad) { return rad * 180 / M_PI; }

// A camera looking level: a column's bearing is then atan2(cx - u, f) on every row.
::world::CameraGeometry level_camera() {
  ::world::CameraGeometry camera = ::world::default_camera_geometry();
  camera.pitch_down = 0;
  return camera;
}

TEST(Percept, StackedYellowAndBlueAreAPoleNotAGoal) {
  const ::world::CameraGeometry camera = level_camera();
  // Yellow-blue-yellow from the bottom (the pole at +y), and a blue goal beside it.
  const RegionResult regions[] = {
      region(vision_fw::kYellow, 30, 37, 60, 69), region(vision_fw::kBlue, 30, 37, 50, 59),
      region(vision_fw::kYellow, 31, 37, 40, 49), region(vision_fw::kBlue, 90, 150, 30, 70),
  };
  ::world::Percept p;
  ::world::find_objects(regions, 4, camera, ::world::default_percept_settings(), p);
  ASSERT_TRUE(p.pole[::world::kPoleYellowBottom].seen);
  EXPECT_FALSE(p.pole[::world::kPoleBlueBottom].seen);
  EXPECT_NEAR(p.pole[::world::kPoleYellowBottom].bearing, std::atan2(80.0 - 34.0, 128.0), 0.01);
  EXPECT_FALSE(p.goal[::world::kYellowGoalIndex].seen) << "the pole's yellow is not a goal";
  ASSERT_TRUE(p.goal[::world::kBlueGoalIndex].seen);
  EXPECT_TRUE(p.goal[::world::kBlueGoalIndex].left_post_seen);
  EXPECT_TRUE(p.goal[::world::kBlueGoalIndex].right_post_seen);
  EXPECT_NEAR(p.goal[::world::kBlueGoalIndex].left_post_bearing, std::atan2(80.0 - 90, 128.0), 1e-4);
  EXPECT_FALSE(p.goal[::world::kBlueGoalIndex].keeper_seen);

  // Blue at the bottom: the other pole.
  const RegionResult other[] = {region(vision_fw::kBlue, 100, 106, 60, 69), region(vision_fw::kYellow, 100, 106, 50, 59),
                                region(vision_fw::kBlue, 100, 106, 40, 49)};
  ::world::find_objects(other, 3, camera, ::world::default_percept_settings(), p);
  EXPECT_TRUE(p.pole[::world::kPoleBlueBottom].seen);
  EXPECT_FALSE(p.pole[::world::kPoleYellowBottom].seen);
  EXPECT_FALSE(p.goal[::world::kBlueGoalIndex].seen);
}

TEST(Percept, AGoalSplitByItsKeeperIsMergedAndTheKeeperFound) {
  const ::world::CameraGeometry camera = level_camera();
  const RegionResult regions[] = {
      region(vision_fw::kYellow, 20, 60, 30, 70), region(vision_fw::kYellow, 85, 140, 32, 70),
      region(vision_fw::kBlack, 64, 80, 35, 75),
  };
  ::world::Percept p;
  ::world::find_objects(regions, 3, camera, ::world::default_percept_settings(), p);
  const ::world::GoalSighting& g = p.goal[::world::kYellowGoalIndex];
  ASSERT_TRUE(g.seen);
  EXPECT_NEAR(g.left_post_bearing, std::atan2(80.0 - 20, 128.0), 1e-4);
  EXPECT_NEAR(g.right_post_bearing, std::atan2(80.0 - 141, 128.0), 1e-4);
  EXPECT_NEAR(g.centre_bearing, std::atan2(80.0 - 80.5, 128.0), 1e-4);
  ASSERT_TRUE(g.keeper_seen);
  EXPECT_NEAR(g.keeper_bearing, std::atan2(80.0 - 72.5, 128.0), 1e-4) << "the black region's centroid";

  // Without a black region the keeper is the gap's middle; a yellow region
  // at other rows (a far pole's part, noise) is not merged.
  const RegionResult gap_only[] = {region(vision_fw::kYellow, 20, 60, 30, 70), region(vision_fw::kYellow, 85, 140, 32, 70),
                                   region(vision_fw::kYellow, 150, 155, 0, 8)};
  ::world::find_objects(gap_only, 3, camera, ::world::default_percept_settings(), p);
  ASSERT_TRUE(p.goal[::world::kYellowGoalIndex].keeper_seen);
  EXPECT_NEAR(p.goal[::world::kYellowGoalIndex].keeper_bearing, std::atan2(80.0 - 73, 128.0), 1e-4);
  EXPECT_NEAR(p.goal[::world::kYellowGoalIndex].right_post_bearing, std::atan2(80.0 - 141, 128.0), 1e-4);

  // A goal cut by the image's edge has no post on that side.
  const RegionResult cut[] = {region(vision_fw::kYellow, 0, 60, 30, 70)};
  ::world::find_objects(cut, 1, camera, ::world::default_percept_settings(), p);
  EXPECT_FALSE(p.goal[::world::kYellowGoalIndex].left_post_seen);
  EXPECT_TRUE(p.goal[::world::kYellowGoalIndex].right_post_seen);
}

TEST(Percept, TheBallsDistanceFromItsRow) {
  ::world::CameraGeometry camera = ::world::default_camera_geometry();
  // A ball 1.2 m ahead: its centre's depression below the horizon.
  const double depression = std::atan2(camera.height_m - 0.0325, 1.2);
  const double v = camera.cy + camera.focal_px * std::tan(depression - camera.pitch_down);
  const RegionResult ball = region(vision_fw::kOrange, 78, 81, uint8_t(v - 2.5), uint8_t(v + 1.5));
  ::world::Percept p;
  ::world::find_objects(&ball, 1, camera, ::world::default_percept_settings(), p);
  ASSERT_TRUE(p.ball.seen);
  EXPECT_NEAR(p.ball.distance, 1.2, 0.06);
  EXPECT_NEAR(p.ball.bearing, 0.0, 0.01);
  // Too small: noise.
  const RegionResult speck = region(vision_fw::kOrange, 10, 10, 10, 10);
  ::world::find_objects(&speck, 1, camera, ::world::default_percept_settings(), p);
  EXPECT_FALSE(p.ball.seen);
}

// The simulated camera's view through vision_fw's region growing: the
// goals' posts and the poles at their true bearings.
TEST(Percept, TheSimulatedCamerasLandmarksAtTheirBearings) {
  struct View {
    Pose2 pose;
    double pan;
  };
  const View views[] = {{{0, 0, 0}, 0}, {{-1.0, 0.5, 0.2}, 0}, {{0.5, -0.3, float(M_PI)}, 0.1}, {{0, -1.0, float(M_PI / 2)}, 0},
                        {{0.3, 1.0, float(-M_PI / 2)}, 0}};
  int checked = 0;
  for (const View& view : views) {
    ::world::Percept percept;
    std::vector<host::localization::BearingSeen> seen = host::localization::camera_bearings(view.pose, view.pan, 3, &percept);
    EXPECT_FALSE(seen.empty()) << view.pose.x << "," << view.pose.y << "," << view.pose.theta;
    for (const auto& b : seen) {
      const double truth = ::world::expected_bearing(view.pose, ::world::landmark_position(b.landmark));
      EXPECT_LT(std::fabs(deg(::world::wrap_angle(float(b.bearing - truth)))), 1.5)
          << "landmark " << int(b.landmark) << " from " << view.pose.x << "," << view.pose.y;
      ++checked;
    }
  }
  EXPECT_GE(checked, 7);
}

TEST(PoseEkf, BearingsPullAnOffsetEstimateToTheTruth) {
  const Pose2 truth{-1.0f, 0.5f, 0.3f};
  ::world::PoseEkf ekf;
  ::world::ekf_reset(ekf, Pose2{-0.6f, 0.2f, 0.4f}, 0.5f, 0.3f);
  const ::world::EkfNoise noise = ::world::default_ekf_noise();
  for (int round = 0; round < 20; ++round)
    for (uint8_t l : {::world::kYellowGoalLeftPost, ::world::kYellowGoalRightPost, ::world::kPoleYby, ::world::kPoleByb}) {
      const Point2 at = ::world::landmark_position(l);
      EXPECT_TRUE(::world::ekf_update_bearing(ekf, at, ::world::expected_bearing(truth, at), noise));
    }
  EXPECT_NEAR(ekf.mean.x, truth.x, 0.05);
  EXPECT_NEAR(ekf.mean.y, truth.y, 0.05);
  EXPECT_NEAR(ekf.mean.theta, truth.theta, 0.02);
  EXPECT_LT(ekf.cov[0], 0.01);
}

TEST(PoseEkf, AnOutlierIsGatedAndChangesNothing) {
  ::world::PoseEkf ekf;
  ::world::ekf_reset(ekf, Pose2{0, 0, 0}, 0.05f, 0.05f);
  const ::world::EkfNoise noise = ::world::default_ekf_noise();
  const ::world::PoseEkf before = ekf;
  // The yellow goal's left post is at +40 degrees; "seen" at -100.
  EXPECT_FALSE(::world::ekf_update_bearing(ekf, ::world::landmark_position(::world::kYellowGoalLeftPost), -1.75f, noise));
  EXPECT_EQ(ekf.mean.x, before.mean.x);
  EXPECT_EQ(ekf.mean.theta, before.mean.theta);
  EXPECT_EQ(ekf.cov[0], before.cov[0]);
  EXPECT_EQ(ekf.rejected, 1);
  // A line foot 3 m to the left matches no line near the centre spot.
  EXPECT_FALSE(::world::ekf_update_line(ekf, Point2{0, 1.0f}, noise));
  EXPECT_EQ(ekf.mean.y, before.mean.y);
}

// Started 0.8 m and 0.3 rad off and sure of it: some bearings still fit
// (the two posts of the far goal), the others are gated out; once the
// rejections outweigh them the filter gives the pose up, widens its
// covariance, takes the next measurements ungated and converges on the
// truth. (With the lost test "in a row" it never did: the fitting posts
// kept resetting it.)
TEST(PoseEkf, ALostEstimateWidensAndFindsTheRobotAgain) {
  const Pose2 truth{-1.0f, 0.8f, 0.2f};
  ::world::PoseEkf ekf;
  ::world::ekf_reset(ekf, Pose2{-0.3f, 0.4f, 0.5f}, 0.05f, 0.05f);
  const ::world::EkfNoise noise = ::world::default_ekf_noise();
  for (int round = 0; round < 40; ++round)
    for (uint8_t l : {::world::kYellowGoalLeftPost, ::world::kYellowGoalRightPost, ::world::kPoleYby, ::world::kBlueGoalLeftPost})
      ::world::ekf_update_bearing(ekf, ::world::landmark_position(l),
                                  ::world::expected_bearing(truth, ::world::landmark_position(l)), noise);
  EXPECT_GE(ekf.rejected, noise.lost_after) << "first gated out";
  EXPECT_GT(ekf.accepted, 100) << "then accepted";
  EXPECT_NEAR(ekf.mean.x, truth.x, 0.05);
  EXPECT_NEAR(ekf.mean.y, truth.y, 0.05);
  EXPECT_NEAR(ekf.mean.theta, truth.theta, 0.02);
}

TEST(PoseEkf, ALineCorrectsTheDistanceToIt) {
  // Near the yellow goal line, looking at it: the estimate is 0.3 m off in x.
  const Pose2 truth{2.0f, 0.2f, 0.0f};
  ::world::PoseEkf ekf;
  ::world::ekf_reset(ekf, Pose2{1.7f, 0.2f, 0.0f}, 0.4f, 0.05f);
  const ::world::EkfNoise noise = ::world::default_ekf_noise();
  Point2 foot;
  ASSERT_TRUE(::world::expected_line_foot(truth, ::world::field_line(5), foot));  // the goal area's front line at 2.4
  EXPECT_NEAR(foot.x, 0.4, 1e-5);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(::world::ekf_update_line(ekf, foot, noise));
  EXPECT_NEAR(ekf.mean.x, truth.x, 0.05);
  EXPECT_NEAR(ekf.mean.y, truth.y, 0.05) << "a line across x says nothing about y";
}

TEST(WorldModel, TeamMatesAndTheBallAgeOut) {
  ::world::WorldModel w;
  ::world::world_init(w, 2, Pose2{0, 0, 0});
  ::world::TeamMate mate{};
  mate.id = 3;
  mate.pose = Pose2{1, 1, 0};
  EXPECT_TRUE(::world::world_on_team_mate(w, mate, 100));
  mate.id = 2;
  EXPECT_FALSE(::world::world_on_team_mate(w, mate, 100)) << "our own id";
  mate.id = 3;
  mate.pose.x = 1.5f;
  EXPECT_TRUE(::world::world_on_team_mate(w, mate, 200));
  int valid = 0;
  for (const auto& m : w.mates) valid += m.valid;
  EXPECT_EQ(valid, 1) << "the same mate updates its slot";
  EXPECT_FLOAT_EQ(w.mates[0].pose.x, 1.5f);
  ::world::world_tick(w, 200 + ::world::kTeamMateTimeoutMs + 1);
  EXPECT_FALSE(w.mates[0].valid);

  ::world::Percept p{};
  p.ball = ::world::BallSighting{true, 0.0f, 1.0f};
  ::world::world_on_percept(w, p, 5000);
  ASSERT_TRUE(w.ball.known);
  ::world::world_on_odometry(w, ::world::Odometry{0.3f, 0, 0});
  EXPECT_NEAR(w.ball.relative.x, 0.7, 1e-5) << "the ball stays on the field as the robot walks";
  ::world::world_tick(w, 5000 + ::world::kBallTimeoutMs + 1);
  EXPECT_FALSE(w.ball.known);
}

TEST(WorldModel, PostureFromTheImu) {
  ::world::WorldModel w;
  ::world::world_init(w, 1, Pose2{0, 0, 0});
  ::world::world_on_attitude(w, 0.2f, 0.1f);
  EXPECT_EQ(w.posture, ::world::Posture::kUpright);
  ::world::world_on_attitude(w, 1.4f, 0.0f);
  EXPECT_EQ(w.posture, ::world::Posture::kFallenFront);
  ::world::world_on_attitude(w, -1.5f, 0.0f);
  EXPECT_EQ(w.posture, ::world::Posture::kFallenBack);
  ::world::world_on_attitude(w, 0.0f, 1.3f);
  EXPECT_EQ(w.posture, ::world::Posture::kFallenSide);
  EXPECT_GT(w.roll, 0) << "on the right side";
  // Lying, the angle across the fall reads anything near +-90 degrees (up.z
  // is near 0): on the left side with the pitch at 1.3 rad it is still the
  // side (the old rule took the pitch first: the front), on the belly with
  // the roll at 1.2 rad still the front; an IMU that lost track after a
  // roll, the pitch near -180 and the roll near 0, lies on its back.
  ::world::world_on_attitude(w, 1.3f, -1.5f);
  EXPECT_EQ(w.posture, ::world::Posture::kFallenSide);
  EXPECT_LT(w.roll, 0);
  ::world::world_on_attitude(w, 1.55f, 1.2f);
  EXPECT_EQ(w.posture, ::world::Posture::kFallenFront);
  ::world::world_on_attitude(w, -3.07f, 0.07f);
  EXPECT_EQ(w.posture, ::world::Posture::kFallenBack);
}

// The comparison: the same runs for odometry alone, the EKF and the
// particle filter. Both filters must beat odometry by far and stay within
// a bound; the figures are in make bench (world.*_pose_error_m).
TEST(Localization, EkfAndParticleFilterOnTheSameRuns) {
  double ekf_sum = 0, pf_sum = 0;
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    host::localization::RunSettings s;
    s.seed = seed;
    s.duration_s = 90;
    const host::localization::Run run = host::localization::simulate_run(s);
    const auto odo = host::localization::run_odometry(run);
    const auto ekf = host::localization::run_ekf(run, s);
    const auto pf = host::localization::run_particle_filter(run, s, 300);
    std::printf("seed %u: odometry %.3f m, EKF %.3f m (max %.3f, heading %.1f deg), PF %.3f m (max %.3f, heading %.1f deg)\n",
                seed, odo.mean_position_m, ekf.mean_position_m, ekf.max_position_m, deg(ekf.mean_heading_rad),
                pf.mean_position_m, pf.max_position_m, deg(pf.mean_heading_rad));
    EXPECT_LT(ekf.mean_position_m, 0.25);
    EXPECT_LT(pf.mean_position_m, 0.25);
    EXPECT_LT(ekf.mean_position_m, 0.5 * odo.mean_position_m);
    EXPECT_LT(pf.mean_position_m, 0.5 * odo.mean_position_m);
    ekf_sum += ekf.mean_position_m;
    pf_sum += pf.mean_position_m;
  }
  std::printf("mean over 3 runs: EKF %.3f m, PF %.3f m\n", ekf_sum / 3, pf_sum / 3);
}

TEST(Localization, TheParticleFilterFindsAKidnappedRobot) {
  host::localization::RunSettings s;
  s.seed = 5;
  s.duration_s = 60;
  const host::localization::Run run = host::localization::simulate_run(s);
  host::localization::ParticleSettings ps;
  ps.particles = 1000;
  host::localization::ParticleFilter pf(ps, 9);
  pf.reset_uniform();
  const ::world::EkfNoise noise = ::world::default_ekf_noise();
  double error = 0;
  for (const auto& step : run.steps) {
    pf.predict(step.reported, noise);
    for (const auto& b : step.bearings) pf.update_bearing(::world::landmark_position(b.landmark), b.bearing, 0.035);
    for (const auto& foot : step.line_feet) pf.update_line(foot, 0.125);
    pf.resample_if_needed();
    const Pose2 e = pf.estimate();
    error = std::hypot(e.x - step.truth.x, e.y - step.truth.y);
  }
  EXPECT_LT(error, 0.3) << "from a uniform start the filter ends on the robot";
}

TEST(Localization, CameraRunThroughRegionGrowing) {
  host::localization::RunSettings s;
  s.seed = 2;
  s.duration_s = 24;
  s.vision = host::localization::VisionSource::kCamera;
  const host::localization::Run run = host::localization::simulate_run(s);
  int bearings = 0;
  for (const auto& step : run.steps) bearings += int(step.bearings.size());
  EXPECT_GT(bearings, int(run.steps.size()) / 2);
  const auto odo = host::localization::run_odometry(run, 5);
  const auto ekf = host::localization::run_ekf(run, s, 5);
  const auto pf = host::localization::run_particle_filter(run, s, 300, 5);
  std::printf("camera run: %d bearings in %zu frames; odometry %.3f m, EKF %.3f m, PF %.3f m\n", bearings,
              run.steps.size(), odo.mean_position_m, ekf.mean_position_m, pf.mean_position_m);
  EXPECT_LT(ekf.mean_position_m, 0.3);
  EXPECT_LT(pf.mean_position_m, 0.3);
}

}  // namespace
