// The attacker scenario's parts that need no robot (docs/playing.md): the
// goal detector and the referee on field.hpp's geometry, the start poses
// drawn from the seed, robot_sim's new options, and the camera-to-world
// chain the attacker sees through: a rendered frame, vision_fw's region
// growing through the built-in LUT, cm5_os/world's blob post-processing.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cm5_os/world/percept.hpp"
#include "host/sim/goal_detector.hpp"
#include "host/sim/options.hpp"
#include "host/sim/play_start.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/world/camera.hpp"
#include "vision_fw/colour_lut.hpp"

namespace {

using host::GoalSide;

const host::world::FieldGeometry kField;
const double kR = kField.ball_diameter / 2;  // 3.25 cm
const double kLine = kField.length / 2 + kField.line_width / 2;  // the goal line's far edge, 3.025 m

GoalSide at(double x, double y, double z = kR) {
  const double ball[3] = {x, y, z};
  return host::ball_in_goal(kField, ball);
}

TEST(GoalDetector, TheWholeBallOverTheLineBetweenThePosts) {
  EXPECT_EQ(at(kLine + kR + 0.001, 0), GoalSide::kYellow);     // just wholly over
  EXPECT_EQ(at(kLine + kR - 0.001, 0), GoalSide::kNone);       // a millimetre of it still over the line
  EXPECT_EQ(at(kField.length / 2, 0), GoalSide::kNone);        // on the line
  EXPECT_EQ(at(kLine + 0.2, 0.75 - kR - 0.001), GoalSide::kYellow);  // inside the left post
  EXPECT_EQ(at(kLine + 0.2, 0.75 - kR + 0.002), GoalSide::kNone);    // touching the post's inner face
  EXPECT_EQ(at(kLine + 0.2, -0.9), GoalSide::kNone);           // beside the goal, over the goal line
  EXPECT_EQ(at(kLine + 0.2, 0, kField.goal_height + 0.1), GoalSide::kNone);  // over the crossbar
  EXPECT_EQ(at(kField.length / 2 + kField.goal_depth + 0.1, 0), GoalSide::kNone);  // behind the back wall
  EXPECT_EQ(at(-kLine - kR - 0.001, 0.2), GoalSide::kBlue);    // the own goal
  EXPECT_EQ(at(0.5, 0), GoalSide::kNone);
}

TEST(GoalDetector, TheRefereePutsABallOutBackOnTheField) {
  double in[2] = {1.0, 1.9};
  EXPECT_FALSE(host::ball_back_in(kField, in));
  EXPECT_EQ(in[0], 1.0);
  double touch[2] = {1.0, 2.1};  // over the +y touch line: on it, 1 m nearer the blue goal
  ASSERT_TRUE(host::ball_back_in(kField, touch));
  EXPECT_DOUBLE_EQ(touch[0], 0.0);
  EXPECT_DOUBLE_EQ(touch[1], 2.0);
  double corner[2] = {3.3, -1.8};  // over the yellow goal line beside the goal
  ASSERT_TRUE(host::ball_back_in(kField, corner));
  EXPECT_DOUBLE_EQ(corner[0], 2.0);
  EXPECT_DOUBLE_EQ(corner[1], -1.5);
}

TEST(PlayStart, SeedsDrawDifferentStartsInTheDocumentedRanges) {
  std::vector<double> xs;
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    const host::PlayStart s = host::play_start(seed);
    EXPECT_GE(s.robot[0], -2.0);
    EXPECT_LT(s.robot[0], -1.0);
    EXPECT_LE(std::fabs(s.robot[1]), 1.0);
    EXPECT_LE(std::fabs(s.robot[2]), 90.0);
    EXPECT_GE(s.ball[0], -0.3);
    EXPECT_LT(s.ball[0], 0.8);
    EXPECT_LE(std::fabs(s.ball[1]), 1.0);
    EXPECT_GE(std::hypot(s.ball[0] - s.robot[0], s.ball[1] - s.robot[1]), 0.7);
    xs.push_back(s.robot[0]);
  }
  const host::PlayStart a = host::play_start(7), b = host::play_start(7);
  EXPECT_EQ(a.robot[2], b.robot[2]);
  EXPECT_NE(xs[0], xs[1]);
}

bool parse(std::vector<const char*> args, host::Options& o, std::string& error) {
  args.insert(args.begin(), "robot_sim");
  bool help = false;
  return host::parse_options(static_cast<int>(args.size()), args.data(), o, help, error);
}

TEST(PlayOptions, AttackerAndBall) {
  host::Options o;
  std::string error;
  ASSERT_TRUE(parse({"--controller", "attacker", "--ball", "1.5,-0.25"}, o, error)) << error;
  EXPECT_EQ(o.world, "field");
  EXPECT_EQ(o.robot, "fumanoid2009");
  EXPECT_TRUE(o.ball_given);
  EXPECT_DOUBLE_EQ(o.ball[1], -0.25);
  for (std::vector<const char*> bad : {std::vector<const char*>{"--ball", "1"}, {"--ball", "1,x"}, {"--ball", "9,0"},
                                       {"--controller", "attacker", "--robot", "bioloid2007"},
                                       {"--controller", "attacker", "--vx", "0.2"}, {"--world", "bench", "--ball", "0,0"}}) {
    host::Options p;
    error.clear();
    EXPECT_FALSE(parse(bad, p, error)) << bad[0] << " " << bad[1];
    EXPECT_FALSE(error.empty());
  }
}

TEST(PlayOptions, Match) {
  host::Options o;
  std::string error;
  ASSERT_TRUE(parse({"--match", "2v2", "--match-blind", "--seed", "3"}, o, error)) << error;
  EXPECT_EQ(o.match, "2v2");
  EXPECT_TRUE(o.match_blind);
  EXPECT_EQ(o.controller, "attacker");  // every robot plays
  EXPECT_EQ(o.world, "field");
  for (std::vector<const char*> bad :
       {std::vector<const char*>{"--match", "3v3"}, {"--match-blind"}, {"--match", "keeper", "--controller", "walk"},
        {"--match", "keeper", "--pty"}, {"--match", "keeper", "--log", "x.csv"}}) {
    host::Options p;
    error.clear();
    EXPECT_FALSE(parse(bad, p, error)) << bad[0];
    EXPECT_FALSE(error.empty());
  }
}

// The chain the attacker sees through, on the 2009 robot's walking camera
// (0.52 m up): a ball at a known place is found at its bearing and
// distance, with the head panned; and a pole's yellow-green edge, whose
// mixed chroma reads orange, is no ball.
world::Percept see(double x, double y, double yaw, double pitch, double pan, const double ball[3]) {
  const host::world::CameraIntrinsics k = host::world::pinhole_camera();
  host::world::CameraScene scene;
  for (int i = 0; i < 3; ++i) scene.ball[i] = ball[i];
  const host::world::CameraFrame frame =
      host::world::render(k, host::world::camera_looking(x, y, 0.52, yaw + pan, pitch), scene, {});
  const std::vector<vision_fw::RegionResult> regions = host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4);
  world::CameraGeometry camera = world::default_camera_geometry();
  camera.focal_px = float(k.focal_px());
  camera.height_m = 0.52f;
  camera.pitch_down = float(pitch);
  camera.pan = float(pan);
  world::Percept p;
  world::find_objects(regions.data(), static_cast<uint8_t>(regions.size()), camera, world::default_percept_settings(), p);
  return p;
}

TEST(PlayVision, TheBallAtItsBearingAndDistanceThroughRegionGrowing) {
  struct Case {
    double bx, by, pitch, pan;
  };
  // From (-2, 1) facing +x: ahead, to the left with the head turned, at the
  // feet looking down, to the right. (Not over the centre circle: there its
  // white and green fragments fill vision_fw's 20 growing regions and the
  // ball is not among them, as on the module.)
  for (const Case& c : {Case{-0.8, 1.0, 0.45, 0.0}, Case{-1.6, 1.4, 0.5, 0.6}, Case{-1.7, 0.95, 1.0, -0.2},
                        Case{-0.9, 0.55, 0.3, -0.3}}) {
    const double ball[3] = {c.bx, c.by, kR};
    const world::Percept p = see(-2.0, 1.0, 0.0, c.pitch, c.pan, ball);
    const double d = std::hypot(c.bx + 2.0, c.by - 1.0), bearing = std::atan2(c.by - 1.0, c.bx + 2.0);
    ASSERT_TRUE(p.ball.seen) << c.bx << "," << c.by;
    EXPECT_NEAR(p.ball.bearing, bearing, 1.5 * M_PI / 180) << c.bx << "," << c.by;
    EXPECT_NEAR(p.ball.distance, d, 0.08 * d) << c.bx << "," << c.by;
  }
}

TEST(PlayVision, APolesOrangeEdgeIsNoBall) {
  // The robot of seed 1's start, looking at the +y pole; the ball behind it.
  const double ball[3] = {-3.0, -1.5, kR};
  const world::Percept p = see(-0.98, 1.29, 0.99, 0.3, -0.16 - 0.02, ball);
  EXPECT_TRUE(p.pole[world::kPoleYellowBottom].seen);
  EXPECT_FALSE(p.ball.seen) << "a ghost at " << p.ball.bearing;
}

}  // namespace
