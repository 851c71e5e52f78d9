// The attacker on the simulated fumanoid2009 (robot_sim --controller
// attacker, docs/playing.md): cm5_os's planner, the walking engine, the
// camera rendered from the ODE head through vision_fw's region growing into
// the world model, every servo over the bus. Short scenes, each a real
// run of the same code `make sim` plays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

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

// From a scene log (--scene, docs/viewer.md): at the ball's first touch
// (the last row before it moved 5 mm from its start), the ball's and the
// feet's offsets across the trunk's heading (m, + left).
struct Touch {
  bool found = false;
  double t = 0, ball = 0, left = 0, right = 0;
};
Touch first_touch(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::map<std::string, std::size_t> col;
  std::vector<double> prev, start;
  Touch touch;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (col.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) col[cells[i]] = i;
      continue;
    }
    std::vector<double> v;
    for (const std::string& c : cells) v.push_back(std::stod(c));
    auto at = [&](const std::vector<double>& row, const char* name) { return row.at(col.at(name)); };
    if (start.empty()) start = v;
    if (!prev.empty() && std::hypot(at(v, "ball_x") - at(start, "ball_x"), at(v, "ball_y") - at(start, "ball_y")) > 0.005) {
      const double qw = at(prev, "trunk_qw"), qx = at(prev, "trunk_qx"), qy = at(prev, "trunk_qy"), qz = at(prev, "trunk_qz");
      const double yaw = std::atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz));
      auto across = [&](const char* x, const char* y) {
        return -(at(prev, x) - at(prev, "trunk_x")) * std::sin(yaw) + (at(prev, y) - at(prev, "trunk_y")) * std::cos(yaw);
      };
      touch.found = true;
      touch.t = at(prev, "time_s");
      touch.ball = across("ball_x", "ball_y");
      touch.left = across("left_foot_x", "left_foot_y");
      touch.right = across("right_foot_x", "right_foot_y");
      return touch;
    }
    prev = v;
  }
  return touch;
}

// The ball 0.8 m in front of the yellow goal, the robot 0.6 m behind it:
// seen at once, walked to, and the walking kick puts it in. With the feet
// apart (the default width, coming in as the kick speeds up to 0.3 m/s)
// the ball is lined up on a foot, its centre over the foot's inner edge
// (cm5_os/csbp's GoToBall and Kick, docs/playing.md "The kick"): centred
// between the feet, as before, it went through the gap and out over the
// side line here, and this test ran on the narrow walk (width=0).
TEST(PlayRobot, TheAttackerScoresABallInFrontOfTheGoal) {
  host::RobotRunResult r;
  host::Options o = attacker(1.6, 0.1, 0, 2.2, 0.0, 25.0);
  o.scene_path = ::testing::TempDir() + "play_robot_kick.scene";
  ASSERT_EQ(host::run_robot(o, &r), 0);
  // The first touch: the kicking foot's toes meet the ball, at least 1 cm
  // of it in front of the 10 cm sole (centre to centre under 5 + 3.25 - 1
  // cm): 6.5 cm here, the ball 1.8 cm right of the trunk's centre line, the
  // right foot 8.2 cm (the width coming in: 6.5 cm at the hips alone, 11
  // cm in full). Centred between the feet, as before, it was 7.8 cm from
  // the nearer foot, brushed and went through.
  const Touch touch = first_touch(o.scene_path);
  std::remove(o.scene_path.c_str());
  ASSERT_TRUE(touch.found);
  EXPECT_GT(touch.t, 4.0);
  const double to_foot = std::min(std::fabs(touch.ball - touch.left), std::fabs(touch.ball - touch.right));
  EXPECT_LT(to_foot, 0.05 + 0.0325 - 0.01) << "ball " << touch.ball << ", feet " << touch.left << " / " << touch.right;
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
