// The attacker on the simulated fumanoid2009 (robot_sim --controller
// attacker, docs/playing.md): cm5_os's planner, the walking engine, the
// camera rendered from the ODE head through vision_fw's region growing into
// the world model, every servo over the bus. Short scenes, each a real
// run of the same code `make sim` plays.
#include <gtest/gtest.h>

#include <cmath>

#include "host/sim/options.hpp"
#include "host/sim/robot_run.hpp"

namespace {

host::Options attacker(double x, double y, double yaw_deg, double ball_x, double ball_y, double duration) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.controller = "attacker";
  o.start[0] = x, o.start[1] = y, o.start[2] = yaw_deg;
  o.start_given = true;
  o.ball[0] = ball_x, o.ball[1] = ball_y;
  o.ball_given = true;
  o.duration_s = duration;
  return o;
}

// The ball 0.8 m in front of the yellow goal, the robot 0.6 m behind it:
// seen at once, walked to, and the walking kick puts it in.
// On the narrow walk (width=0): with the feet apart (the default width,
// full at the walking kick's 0.3 m/s) the ball, centred between the feet,
// goes between them and out over the side line here (docs/walking.md,
// short of the target); a slower width_rate or a wait before it (1-1.5 s)
// kept this scene but lost the attacker's seeds (7 of 10).
TEST(PlayRobot, TheAttackerScoresABallInFrontOfTheGoal) {
  host::RobotRunResult r;
  host::Options o = attacker(1.6, 0.1, 0, 2.2, 0.0, 25.0);
  o.walk_set = "width=0";
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_TRUE(r.scored) << "ball at " << r.ball_end[0] << "," << r.ball_end[1];
  EXPECT_FALSE(r.own_goal);
  EXPECT_GT(r.time_to_score_s, 2.0);   // it had to get there
  EXPECT_LT(r.time_to_score_s, 25.0);
  EXPECT_EQ(r.falls, 0u);
  EXPECT_GT(r.distance_walked_m, 0.3);
  EXPECT_GT(r.frames_with_ball, r.frames / 3) << "the camera saw the ball in " << r.frames_with_ball << " of " << r.frames;
  // The EKF on bearings alone near the goal: 0.44 m mean here (docs/playing.md).
  EXPECT_LT(r.pose_error_m, 0.6);
  // 10 frames a second, the run stopped at the goal.
  EXPECT_NEAR(r.frames, r.time_to_score_s * 10.0, 2.0);
  EXPECT_NEAR(r.sim_time_s, r.time_to_score_s, 0.05);
  EXPECT_GT(r.bus_load_pct, 10.0);
  EXPECT_LT(r.bus_load_pct, 80.0);
}

// The ball behind the robot: nothing in view at first, so the attacker
// turns (SearchBall) and nods its head until the camera finds it; by then
// it has turned round and walked towards it.
TEST(PlayRobot, TheAttackerFindsABallBehindItAndWalksToIt) {
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(attacker(0.0, 0.0, 180, 1.0, 0.3, 14.0), &r), 0);
  EXPECT_EQ(r.falls, 0u);
  EXPECT_FALSE(r.scored);
  EXPECT_GT(r.frames_with_ball, 10u);
  // Started 1.04 m from the ball facing away; it came nearer.
  EXPECT_GT(r.distance_walked_m, 0.2);
}

// The feet apart (width, on by default) only from width_from (0.13 m/s):
// at the dribble's 0.12 m/s the stance is narrow. From play_start's seed 1
// (robot_sim --controller attacker --seed 1) the attacker scores at 25.8 s
// without a fall; wide at the dribble too (width_from=0) its left foot,
// 11 cm out, comes down on the ball it dribbles and it does not score in
// 30 s (with the width in the servos' roll, before it went through the
// steps, it fell at 25.1 s and 22 times in 120 s).
TEST(PlayRobot, TheAttackerDribblesWithTheFeetNarrowAndScores) {
  host::Options o = attacker(-1.44837866, 0.95225004, 68.0932909, 0.739758676, 0.570059442, 30.0);
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_TRUE(r.scored) << "ball at " << r.ball_end[0] << "," << r.ball_end[1];
  EXPECT_EQ(r.falls, 0u);
  o.walk_set = "width_from=0";
  host::RobotRunResult wide;
  ASSERT_EQ(host::run_robot(o, &wide), 0);
  EXPECT_FALSE(wide.scored) << "wide at the dribble";
}

}  // namespace
