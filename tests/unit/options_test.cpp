// robot_sim's command line: what each option sets, and a clear error (no
// crash, nothing half set) for every kind of bad argument.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "host/sim/options.hpp"

namespace {

struct Parsed {
  bool ok;
  bool help;
  std::string error;
  host::Options options;
};

Parsed parse(std::vector<const char*> args) {
  args.insert(args.begin(), "robot_sim");
  Parsed p;
  p.ok = host::parse_options(static_cast<int>(args.size()), args.data(), p.options, p.help, p.error);
  return p;
}

TEST(Options, TheBenchIsTheDefaultWithOneAx12) {
  Parsed p = parse({});
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.options.world, "bench");
  ASSERT_EQ(p.options.devices.size(), 1u);
  EXPECT_EQ(p.options.devices[0].id, 1);
}

TEST(Options, ARobotMeansTheFieldAndTheFumanoidIsTheFieldsDefault) {
  Parsed p = parse({"--robot", "bioloid2007", "--duration", "3", "--seed", "9", "--script", "stand"});
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.options.world, "field");
  EXPECT_EQ(p.options.robot, "bioloid2007");
  EXPECT_EQ(p.options.script, "stand");
  EXPECT_DOUBLE_EQ(p.options.duration_s, 3.0);
  EXPECT_EQ(p.options.seed, 9u);
  EXPECT_TRUE(p.options.devices.empty());
  Parsed q = parse({"--world", "field"});
  ASSERT_TRUE(q.ok) << q.error;
  EXPECT_EQ(q.options.robot, "fumanoid2009");
  EXPECT_EQ(q.options.script, "scripted");
}

TEST(Options, PushesAreTimesAndImpulses) {
  Parsed p = parse({"--world", "field", "--push", "2.5:0.3,-0.1,0", "--push", "4:0,0,1e-1"});
  ASSERT_TRUE(p.ok) << p.error;
  ASSERT_EQ(p.options.pushes.size(), 2u);
  EXPECT_DOUBLE_EQ(p.options.pushes[0].time_s, 2.5);
  EXPECT_DOUBLE_EQ(p.options.pushes[0].impulse[0], 0.3);
  EXPECT_DOUBLE_EQ(p.options.pushes[0].impulse[1], -0.1);
  EXPECT_DOUBLE_EQ(p.options.pushes[1].impulse[2], 0.1);
  EXPECT_FALSE(p.options.pushes[0].robot_frame);
  Parsed q = parse({"--world", "field", "--push", "5:0,2,0:robot"});
  ASSERT_TRUE(q.ok) << q.error;
  ASSERT_EQ(q.options.pushes.size(), 1u);
  EXPECT_TRUE(q.options.pushes[0].robot_frame);
  EXPECT_DOUBLE_EQ(q.options.pushes[0].impulse[1], 2.0);
  EXPECT_DOUBLE_EQ(q.options.pushes[0].duration_s, 0.0);  // a spike
  // With a duration (a hand's push), in the robot's frame or the world's.
  Parsed r = parse({"--world", "field", "--push", "5:-2,0,0:robot:0.1", "--push", "6:0,2,0:0.25"});
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.options.pushes.size(), 2u);
  EXPECT_TRUE(r.options.pushes[0].robot_frame);
  EXPECT_DOUBLE_EQ(r.options.pushes[0].duration_s, 0.1);
  EXPECT_DOUBLE_EQ(r.options.pushes[0].impulse[0], -2.0);
  EXPECT_FALSE(r.options.pushes[1].robot_frame);
  EXPECT_DOUBLE_EQ(r.options.pushes[1].duration_s, 0.25);
}

TEST(Options, LyingStartsOnTheField) {
  Parsed p = parse({"--world", "field", "--controller", "attacker", "--lying", "left"});
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.options.lying, "left");
  EXPECT_TRUE(parse({"--world", "field"}).options.lying.empty());
}

TEST(Options, BadArgumentsGetAnErrorNamingThem) {
  const std::vector<std::vector<const char*>> bad = {
      {"--world", "moon"},
      {"--robot", "nao"},
      {"--script", "dance"},
      {"--push", "1:2,3"},
      {"--push", "1:2,3,4,5"},
      {"--push", "x:1,2,3"},
      {"--push", "-1:1,2,3"},
      {"--push", "1;1,2,3"},
      {"--push", "1:1,,3"},
      {"--push", "1:1,2,3:trunk"},
      {"--push", "1:1,2,3:"},
      {"--push", "1:1,2,3:0.1:robot"},  // the frame before the duration
      {"--push", "1:1,2,3:robot:11"},   // at most 10 s
      {"--push", "1:1,2,3:robot:-0.1"},
      {"--push", "1:1,2,3:0.1:0.2"},
      {"--world", "field", "--device", "servo:1"},
      {"--world", "bench", "--robot", "fumanoid2009"},
      {"--push", "1:0,0,0"},  // no robot on the bench
      {"--lying", "back"},    // nor to lie down
      {"--world", "field", "--lying", "belly"},
      {"--world", "bench", "--scene", "run.scene"},  // no robot on the bench
      {"--duration", "0"},
      {"--duration", "nan"},
      {"--seed", "1.5"},
      {"--device", "servo:300"},
      {"--device", "servo:1", "--device", "servo:1:rx64"},
      {"--baud", "300000"},  // between 333333 (n = 5) and 285714 (n = 6)
      {"--robot"},
      {"--frobnicate"},
  };
  for (const auto& args : bad) {
    Parsed p = parse(args);
    std::string line;
    for (const char* a : args) line += std::string(a) + " ";
    EXPECT_FALSE(p.ok) << line;
    EXPECT_FALSE(p.error.empty()) << line;
  }
  Parsed p = parse({"--push", "1:2,3"});
  EXPECT_NE(p.error.find("--push '1:2,3'"), std::string::npos) << p.error;
}

TEST(Options, HelpStopsParsing) {
  Parsed p = parse({"--help", "--frobnicate"});
  EXPECT_TRUE(p.ok);
  EXPECT_TRUE(p.help);
  EXPECT_NE(std::string(host::usage()).find("--robot"), std::string::npos);
}

}  // namespace

namespace {

TEST(Options, CameraExposureIsMillisecondsForTheCamerasRobots) {
  EXPECT_DOUBLE_EQ(parse({"--controller", "attacker"}).options.camera_exposure_ms, 0.0);
  Parsed p = parse({"--controller", "attacker", "--camera-exposure", "12.5"});
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_DOUBLE_EQ(p.options.camera_exposure_ms, 12.5);
  EXPECT_TRUE(parse({"--match", "keeper", "--camera-exposure", "0"}).ok);
  for (const char* bad : {"-1", "51", "abc", "10ms", ""}) {
    Parsed q = parse({"--controller", "attacker", "--camera-exposure", bad});
    EXPECT_FALSE(q.ok) << bad;
    EXPECT_NE(q.error.find("--camera-exposure"), std::string::npos) << q.error;
  }
  Parsed q = parse({"--world", "field", "--camera-exposure", "10"});  // no camera in the loop
  EXPECT_FALSE(q.ok);
  EXPECT_NE(q.error.find("--camera-exposure needs"), std::string::npos) << q.error;
}

}  // namespace
