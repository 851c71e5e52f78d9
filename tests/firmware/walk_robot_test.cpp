// The walking engine on the simulated fumanoid2009 (robot_sim --controller
// walk): every joint driven over the bus by servo_fw, the engine fed back by
// the present positions it reads, the feet board and the IMU board. A few
// simulated seconds each: forward, sideways, turning, a push from the side,
// and the command line's errors.
#include <gtest/gtest.h>

#include <string>

#include "host/sim/options.hpp"
#include "host/sim/robot_run.hpp"

namespace {

host::Options walk(double vx, double vy, double vyaw, double duration) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.controller = "walk";
  o.vx = vx;
  o.vy = vy;
  o.vyaw = vyaw;
  o.duration_s = duration;
  o.start[2] = 45;  // as robot_sim's default for the walk: no ball in the way
  return o;
}

TEST(WalkRobot, WalksForwardAtTheCommandedPaceWithoutFalling) {
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(walk(0.3, 0, 0, 8.0), &r), 0);
  EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
  // From 2 s (the crouch and the start) to 8 s, with the 0.75 s ramp to 0.3.
  EXPECT_GT(r.mean_speed_mps, 0.15);
  EXPECT_LT(r.mean_speed_mps, 0.35);
  EXPECT_LT(std::abs(r.mean_lateral_speed_mps), 0.05);
  EXPECT_LT(std::abs(r.mean_yaw_rate_rps), 0.15);
  EXPECT_GT(r.steps, 20u);
  EXPECT_EQ(r.failed_transactions, 0u);  // every READ of a present position answered
}

TEST(WalkRobot, WalksSidewaysToTheLeftAndToTheRight) {
  for (double vy : {0.1, -0.1}) {
    host::RobotRunResult r;
    ASSERT_EQ(host::run_robot(walk(0, vy, 0, 8.0), &r), 0);
    EXPECT_FALSE(r.fell) << vy << " at " << r.fell_at_s << " s";
    EXPECT_GT(r.mean_lateral_speed_mps * (vy > 0 ? 1 : -1), 0.04) << vy;
    EXPECT_LT(std::abs(r.mean_speed_mps), 0.05) << vy;
  }
}

TEST(WalkRobot, TurnsOnTheSpot) {
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(walk(0, 0, 0.6, 8.0), &r), 0);
  EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
  EXPECT_GT(r.mean_yaw_rate_rps, 0.3);
  EXPECT_LT(r.mean_yaw_rate_rps, 0.8);
}

TEST(WalkRobot, SurvivesAPushFromTheSideWhileWalking) {
  host::Options o = walk(0.2, 0, 0, 8.0);
  o.pushes.push_back({5.0, {0.0, -2.0, 0.0}});  // 2 N s to the right: the trunk at 0.45 m/s
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_TRUE(r.pushes[0].survived) << "fell at " << r.fell_at_s << " s";
  EXPECT_DOUBLE_EQ(r.pushes[0].impulse_ns, 2.0);
  EXPECT_GT(r.pushes[0].max_tilt_deg, 2.0);  // it was a push
}

TEST(WalkRobot, SurvivesASidePushAlongItsOwnHeading) {
  // --push T:F:robot: 2 N s to the robot's right (its own y, not the
  // field's) at 5 s, in a left stance: the right swing foot catches it.
  host::Options o = walk(0.3, 0, 0, 7.0);
  host::PushSpec push;
  push.time_s = 5.0;
  push.impulse[1] = -2.0;
  push.robot_frame = true;
  o.pushes.push_back(push);
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_TRUE(r.pushes[0].survived) << "fell at " << r.fell_at_s << " s";
  EXPECT_GT(r.pushes[0].max_tilt_deg, 5.0);  // it was a push
}

TEST(WalkRobot, TheUprightLandingCatchesASidePushFromTheRight) {
  // The push reflex (--walk-set upright=0.5,push_tilt=0.14, off by
  // default): 2 N s to the robot's left at 5.4 s, the trunk tilted past
  // 8 deg, the swing foot lands upright by the IMU's tilt and holds it.
  host::Options o = walk(0.3, 0, 0, 7.5);
  o.walk_set = "upright=0.5,push_tilt=0.14";
  host::PushSpec push;
  push.time_s = 5.4;
  push.impulse[1] = 2.0;
  push.robot_frame = true;
  o.pushes.push_back(push);
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_TRUE(r.pushes[0].survived) << "fell at " << r.fell_at_s << " s";
  EXPECT_GT(r.pushes[0].max_tilt_deg, 8.0);  // past push_tilt: the reflex was on
}

TEST(WalkRobot, WithoutTheGyroTermsTheSameSidePushFellsIt) {
  // The walk's push rule is what saves it: with the gyro terms off the
  // walk itself holds at 0.2 m/s, but not through the same push.
  host::Options o = walk(0.2, 0, 0, 8.0);
  o.walk_off = "gyro";
  host::RobotRunResult calm;
  ASSERT_EQ(host::run_robot(o, &calm), 0);
  EXPECT_FALSE(calm.fell) << "without a push, at " << calm.fell_at_s << " s";
  o.pushes.push_back({5.0, {0.0, -2.0, 0.0}});
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_FALSE(r.pushes[0].survived);
  EXPECT_GE(r.fell_at_s, 5.0);
}

TEST(WalkRobot, WithoutTorqueTheSamePushFellsIt) {
  // The push is one that matters: the robot that stands stiffly without
  // walking (the script's stand) goes over under twice it.
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.script = "stand";
  o.duration_s = 5.0;
  o.pushes.push_back({2.0, {0.0, 4.0, 0.0}});
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_TRUE(r.fell);
}

TEST(WalkRobot, BadWalkOptionsAreRefusedClearly) {
  host::Options o = walk(0.2, 0, 0, 1.0);
  o.walk_off = "sync,bogus";
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("--walk-off 'bogus'"), std::string::npos);
  o.walk_off.clear();
  o.walk_set = "step_period=abc";
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("step_period=abc"), std::string::npos);
  o.walk_set.clear();
  o.robot = "bioloid2007";  // 6 servos a leg
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("legs of 7 servos"), std::string::npos);

  host::Options parsed;
  bool help = false;
  std::string error;
  const char* no_controller[] = {"robot_sim", "--robot", "fumanoid2009", "--vx", "0.3"};
  EXPECT_FALSE(host::parse_options(5, no_controller, parsed, help, error));
  EXPECT_NE(error.find("--controller walk"), std::string::npos);
  const char* too_fast[] = {"robot_sim", "--robot", "fumanoid2009", "--controller", "walk", "--vx", "3"};
  EXPECT_FALSE(host::parse_options(7, too_fast, parsed, help, error));
  EXPECT_NE(error.find("--vx '3'"), std::string::npos);
  const char* fine[] = {"robot_sim", "--robot", "fumanoid2009", "--controller", "walk", "--vx", "0.4", "--vyaw", "-0.5"};
  ASSERT_TRUE(host::parse_options(9, fine, parsed, help, error)) << error;
  EXPECT_DOUBLE_EQ(parsed.vx, 0.4);
  EXPECT_DOUBLE_EQ(parsed.vyaw, -0.5);
}

}  // namespace
