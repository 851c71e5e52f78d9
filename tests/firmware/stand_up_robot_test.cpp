// Getting up on the simulated fumanoid2009 (robot_sim --controller attacker
// --lying, docs/playing.md "Standing up"): the robot starts lying, the
// world model's posture from the IMU board starts the role's StandUp, and
// the clips of cm5_os/csbp/motions.cpp play over the bus. The trunk's true
// attitude comes from the run's log.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "host/sim/options.hpp"
#include "host/sim/robot_run.hpp"

namespace {

struct Sample {
  double t, z;
  double front, right, up;  // the world's up in the trunk's axes: the back up (lying on the front), the left up, up
  int feet;                 // the feet board's corners: bits 0-3 the left foot, 4-7 the right
  int motion;               // csbp::MotionId
};

// The up vector from the log's two tilts (pitch = atan2(-up.x, up.z), roll =
// atan2(up.y, up.z), host/world/robot.cpp).
void up_of(double pitch_deg, double roll_deg, Sample& s) {
  const double p = pitch_deg * 3.14159265358979323846 / 180.0, r = roll_deg * 3.14159265358979323846 / 180.0;
  const double sign = std::cos(p) < 0 ? -1.0 : 1.0;
  double v[3] = {sign * std::sin(p) * std::cos(r), sign * std::sin(r) * std::cos(p), sign * std::cos(p) * std::cos(r)};
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  s.front = v[0] / n, s.right = v[1] / n, s.up = v[2] / n;
}

std::vector<Sample> run_attacker(const std::string& lying, const std::vector<host::PushSpec>& pushes, double duration) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.controller = "attacker";
  if (!lying.empty()) {
    // Facing the yellow goal, the ball far to the left: the search turns.
    o.start[0] = -1.5, o.start[1] = 0, o.start[2] = 0;
    o.start_given = true;
    o.ball[0] = 1.5, o.ball[1] = 1.5;
    o.ball_given = true;
  }  // else seed 1's start (host/sim/play_start.hpp)
  o.lying = lying;
  o.pushes = pushes;
  o.duration_s = duration;
  o.log_path = ::testing::TempDir() + "stand_up_" + lying + std::to_string(pushes.size()) + ".csv";
  std::vector<Sample> out;
  if (host::run_robot(o) != 0) return out;
  std::ifstream in(o.log_path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  auto column = [&](const char* name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    return names.size();
  };
  const std::size_t t = column("time_s"), z = column("trunk_z_m"), pitch = column("trunk_pitch_deg"),
                    roll = column("trunk_roll_deg"), feet = column("feet_contacts"), motion = column("motion");
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() < names.size()) continue;
    Sample s;
    s.t = std::stod(cells[t]);
    s.z = std::stod(cells[z]);
    up_of(std::stod(cells[pitch]), std::stod(cells[roll]), s);
    s.feet = std::stoi(cells[feet]);
    s.motion = std::stoi(cells[motion]);
    out.push_back(s);
  }
  std::remove(o.log_path.c_str());
  return out;
}

// The first time from which the condition holds for `hold` seconds, or -1.
template <typename Condition>
double holds_from(const std::vector<Sample>& log, double hold, Condition condition) {
  double since = -1;
  for (const Sample& s : log) {
    if (!condition(s)) since = -1;
    else if (since < 0) since = s.t;
    if (since >= 0 && s.t - since >= hold) return since;
  }
  return -1;
}

std::vector<Sample> run_lying(const std::string& side, double duration) { return run_attacker(side, {}, duration); }

bool standing(const Sample& s) { return s.up > 0.95 && s.z > 0.33; }
bool on_the_back(const Sample& s) { return s.front < -0.9 && std::fabs(s.right) < 0.35; }

// Standing again: upright (u > 0.95) and at the crouch's height (trunk over
// 0.33 m) for 2 s from `stood`, both feet down as it stood, and the walk
// (kMotionWalk, 1) running in the 2 s.
void expect_back_on_its_feet(const std::vector<Sample>& log, double stood) {
  ASSERT_GT(stood, 0) << "never stood";
  bool feet = false, walked = false;
  for (const Sample& s : log) {
    if (s.t >= stood && s.t < stood + 0.3 && (s.feet & 0x0F) && (s.feet & 0xF0)) feet = true;
    if (s.t >= stood && s.t < stood + 2.0 && s.motion == 1) walked = true;
  }
  EXPECT_TRUE(feet) << "both feet down when it stood at " << stood << " s";
  EXPECT_TRUE(walked) << "the attacker walks again";
}

// On the back: sits up (the hips bend, the straight legs' weight holds them
// down), folds the legs flat, rocks onto the feet and rises: on its feet
// within 4.5 s (3.7 s here), then the attacker walks on. The old clip
// (arms behind, legs folded) left it on its back.
TEST(StandUpRobot, FromTheBackItStandsAndWalksAgain) {
  const std::vector<Sample> log = run_lying("back", 7.0);
  ASSERT_GT(log.size(), 100u);
  EXPECT_LT(log.front().front, -0.95) << "starts on the back";
  const double sitting = holds_from(log, 0.2, [](const Sample& s) { return s.up > 0.9 && s.z > 0.12; });
  EXPECT_GT(sitting, 0.2);
  EXPECT_LT(sitting, 1.2);
  const double stood = holds_from(log, 2.0, standing);
  EXPECT_LT(stood, 4.5);
  expect_back_on_its_feet(log, stood);
}

// Lying on the right side, the most common fall: the right arm pushes and
// the robot tips over onto its back within the roll's 2 s; then the back
// stand-up: on its feet within 7 s (5.6 s). The old clips had no roll: the
// front stand-up on the side left it there.
TEST(StandUpRobot, FromTheRightSideItRollsOntoTheBackAndStands) {
  const std::vector<Sample> log = run_lying("right", 9.0);
  ASSERT_GT(log.size(), 100u);
  EXPECT_GT(log.front().right, 0.95) << "starts on the right side";
  const double rolled = holds_from(log, 0.3, on_the_back);
  EXPECT_GT(rolled, 0.5);
  EXPECT_LT(rolled, 2.5);
  const double stood = holds_from(log, 2.0, standing);
  EXPECT_LT(stood, 7.0);
  expect_back_on_its_feet(log, stood);
}

// The mirror, the left arm pushing. Here (seed 1) it stands at 5.1 s but
// falls again walking off and is up for good at 10.2 s; seeds 2-5 at
// 5.1-5.2 s.
TEST(StandUpRobot, FromTheLeftSideItRollsOntoTheBackAndStands) {
  const std::vector<Sample> log = run_lying("left", 13.0);
  ASSERT_GT(log.size(), 100u);
  EXPECT_LT(log.front().right, -0.95) << "starts on the left side";
  const double rolled = holds_from(log, 0.3, on_the_back);
  EXPECT_GT(rolled, 0.5);
  EXPECT_LT(rolled, 2.5);
  EXPECT_GT(holds_from(log, 0.3, standing), 0) << "up after the roll and the back stand-up";
  const double stood = holds_from(log, 2.0, standing);
  EXPECT_LT(stood, 11.0);
  expect_back_on_its_feet(log, stood);
}

// On the belly: over the head onto the back (the arms cannot push the chest
// up), then the back stand-up: on its feet within 9 s (7.2 s).
TEST(StandUpRobot, FromTheFrontItGoesOverOntoItsBackAndStands) {
  const std::vector<Sample> log = run_lying("front", 11.0);
  ASSERT_GT(log.size(), 100u);
  EXPECT_GT(log.front().front, 0.95) << "starts on the front";
  const double over = holds_from(log, 0.3, on_the_back);
  EXPECT_GT(over, 2.0);
  EXPECT_LT(over, 5.0);
  const double stood = holds_from(log, 2.0, standing);
  EXPECT_LT(stood, 9.0);
  expect_back_on_its_feet(log, stood);
}

// Pushed while walking (robot_sim --controller attacker --seed 1 --push
// 2:0,-8,0): it falls on its back and stands again within 6 s of the push.
TEST(StandUpRobot, PushedOverWhileWalkingItGetsUpAgain) {
  const std::vector<Sample> log = run_attacker("", {{2.0, {0.0, -8.0, 0.0}}}, 10.0);
  ASSERT_GT(log.size(), 100u);
  const double fell = holds_from(log, 0.1, [](const Sample& s) { return s.up < 0.5; });
  EXPECT_GT(fell, 2.0);
  EXPECT_LT(fell, 3.0);
  const double stood = holds_from(log, 2.0, [&](const Sample& s) { return s.t > fell && standing(s); });
  EXPECT_LT(stood, 8.0);
  expect_back_on_its_feet(log, stood);
}

}  // namespace
