// The simulated robots in ODE with every device in the loop on the host
// backend (issue 3): standing with torque on and off, io_fw's IMU against
// the true trunk, the feet board against ODE's contacts, determinism, and
// the bus as the only way to move a joint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "host/models/servo_model.hpp"
#include "host/sim/robot_rig.hpp"
#include "host/sim/robot_run.hpp"
#include "host/sim/robot_script.hpp"
#include "host/world/robot_world.hpp"
#include "mcu/dxl/protocol.hpp"

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

host::Options field(const std::string& robot, const std::string& script, double duration) {
  host::Options o;
  o.world = "field";
  o.robot = robot;
  o.script = script;
  o.duration_s = duration;
  return o;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

TEST(Robot, Fumanoid2009StandsThirtySecondsWithTorqueOnThroughAPush) {
  host::Options o = field("fumanoid2009", "stand", 30.0);
  o.pushes.push_back({5.0, {0.3, 0.0, 0.0}});  // 0.3 N s forward: the trunk at 7 cm/s
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_FALSE(r.fell);
  EXPECT_GT(r.sim_time_s, 30.0);
  EXPECT_LT(r.max_trunk_tilt_deg, 5.0);
  EXPECT_LT(r.trunk_distance_m, 0.02);  // it did not walk or slide away
  EXPECT_EQ(r.bus_errors, 0u);
  EXPECT_EQ(r.failed_transactions, 0u);
}

// --push T:FX,FY,FZ[:robot] is what it says: 2 N s is 2 N s of the whole
// robot's momentum (0.45 m/s of its 4.4 kg's centre of mass, thesis table
// 2.6), given in the one physics step at T, along the robot's own heading
// with :robot. The COM's velocity step by step (0.5 ms) around the push.
TEST(Robot, APushGivesTheWholeRobotItsImpulseAlongItsHeading) {
  mcu::host::Scheduler scheduler;
  host::world::RobotModel model;
  ASSERT_TRUE(host::world::robot_model("fumanoid2009", model));
  const double yaw = 0.6;  // rad: the robot's x is the field's (0.83, 0.56)
  host::world::RobotWorld world(scheduler, model, 1, host::world::Physics::kDefaultStep, {}, {0.0, 0.0, yaw});
  host::world::Push push{0.0200, {0.0, 2.0, 0.0}};  // to the robot's left
  push.robot_frame = true;
  world.add_push(push);
  world.start();
  const double h = host::world::Physics::kDefaultStep, mass = model.total_mass();
  double com[60][3];
  for (int k = 0; k < 60; ++k) {  // 10 ms to 40 ms
    scheduler.run_until(mcu::host::kS / 100 + static_cast<mcu::host::Time>(k) * mcu::host::kS / 2000);
    world.robot().centre_of_mass(com[k]);
  }
  int at = -1;
  double jump[3] = {0, 0, 0}, largest = 0;
  for (int k = 1; k + 2 < 60; ++k) {
    double d[3], size = 0;
    for (int i = 0; i < 3; ++i) {
      d[i] = ((com[k + 2][i] - com[k + 1][i]) - (com[k][i] - com[k - 1][i])) / h;
      size += d[i] * d[i];
    }
    if (size > largest) largest = size, at = k, jump[0] = d[0], jump[1] = d[1], jump[2] = d[2];
  }
  ASSERT_GE(at, 0);
  EXPECT_NEAR(mass, 4.4, 1e-9);
  // Momentum given: 2 N s to the left of a robot facing 0.6 rad.
  EXPECT_NEAR(mass * jump[0], -2.0 * std::sin(yaw), 0.06);
  EXPECT_NEAR(mass * jump[1], 2.0 * std::cos(yaw), 0.06);
  EXPECT_NEAR(mass * jump[2], 0.0, 0.06);
  // In one step, at 20 ms: the velocity before and after it are the steps'.
  EXPECT_NEAR(10.0 + at * 0.5, 20.0, 1.01) << "ms";
}

// --push T:F:robot:D spreads the impulse over D s (a hand's push): 2 N s
// over 0.1 s is 20 N for 200 physics steps. Against the same world without
// the push (deterministic: the same seed), the whole robot's momentum
// differs by half the impulse halfway, by all of it at the end, and no one
// step gives more than a few per cent of it (the spike gives it in one).
TEST(Robot, APushWithADurationGivesItsImpulseEvenlyOverIt) {
  const double yaw = 0.6, h = host::world::Physics::kDefaultStep;
  host::world::RobotModel model;
  ASSERT_TRUE(host::world::robot_model("fumanoid2009", model));
  const double mass = model.total_mass();
  const int kSamples = 260;  // 10 ms to 140 ms, every physics step

  double along[2][kSamples];
  for (int pushed = 0; pushed < 2; ++pushed) {
    mcu::host::Scheduler scheduler;
    host::world::RobotWorld world(scheduler, model, 1, h, {}, {0.0, 0.0, yaw});
    if (pushed) {
      host::world::Push push{0.0200, {0.0, 2.0, 0.0}};
      push.robot_frame = true;
      push.duration_s = 0.1;
      world.add_push(push);
    }
    world.start();
    for (int k = 0; k < kSamples; ++k) {
      scheduler.run_until(mcu::host::kS / 100 + static_cast<mcu::host::Time>(k) * mcu::host::kS / 2000);
      double com[3];
      world.robot().centre_of_mass(com);
      along[pushed][k] = -std::sin(yaw) * com[0] + std::cos(yaw) * com[1];  // the robot's y
    }
  }
  auto given = [&](int k) {  // N s more momentum in the pushed world, from the step at k to the next
    const double v1 = (along[1][k + 1] - along[1][k]) / h, v0 = (along[0][k + 1] - along[0][k]) / h;
    const double b1 = (along[1][1] - along[1][0]) / h, b0 = (along[0][1] - along[0][0]) / h;
    return mass * ((v1 - b1) - (v0 - b0));
  };
  EXPECT_NEAR(given(10), 0.0, 0.02);         // 15 ms: before it
  EXPECT_NEAR(given(120), 1.0, 0.1);         // 70 ms: halfway
  EXPECT_NEAR(given(222), 2.0, 0.12);        // 121 ms: just after it
  double largest = 0;
  for (int k = 1; k + 1 < kSamples; ++k) largest = std::max(largest, std::fabs(given(k) - given(k - 1)));
  EXPECT_LT(largest, 0.05) << "N s in one step";
}

TEST(Robot, Fumanoid2009FallsWithTorqueOffUnderTheSamePush) {
  host::Options o = field("fumanoid2009", "limp", 6.0);
  o.pushes.push_back({1.0, {0.3, 0.0, 0.0}});
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_TRUE(r.fell);
  EXPECT_GT(r.fell_at_s, 1.0);  // not before the push
  EXPECT_GT(r.max_trunk_tilt_deg, 45.0);
}

TEST(Robot, Bioloid2007StandsWithTorqueOnAndFallsWithItOff) {
  for (const char* script : {"stand", "limp"}) {
    host::Options o = field("bioloid2007", script, 5.0);
    o.pushes.push_back({1.0, {0.08, 0.0, 0.0}});  // 1.7 kg: about the same trunk speed
    host::RobotRunResult r;
    ASSERT_EQ(host::run_robot(o, &r), 0) << script;
    EXPECT_EQ(r.fell, std::string(script) == "limp") << script;
  }
}

// The scripted sequence read through the master: io_fw's pitch and roll
// against the true trunk angles, the feet board's bits against ODE's.
TEST(Robot, ImuAndFootContactsAgreeWithTheWorldThroughTheScriptedSequence) {
  host::Options o = field("fumanoid2009", "scripted", 18.0);
  host::RobotRig rig(o);
  rig.world().start();
  host::Master master(rig.port());
  host::RobotScript script(rig.scheduler(), master, rig.model(), host::Sequence::kScripted);
  double worst = 0, max_pitch = 0, max_roll = 0;
  int samples = 0, mismatches = 0, left_only = 0, both = 0;
  script.run(o.duration_s, [&](double t, const host::RobotReading& r) {
    ASSERT_TRUE(r.imu_answered && r.feet_answered) << t;
    double pitch, roll;
    rig.robot().trunk_tilt(pitch, roll);
    max_pitch = std::max(max_pitch, std::fabs(pitch * kDeg));
    max_roll = std::max(max_roll, std::fabs(roll * kDeg));
    if (t >= 0.5) {
      worst = std::max(worst, std::fabs(r.imu_pitch_deg - pitch * kDeg));
      worst = std::max(worst, std::fabs(r.imu_roll_deg - roll * kDeg));
    }
    uint8_t truth = rig.robot().foot_contact_bits();
    ++samples;
    if (truth != r.feet_contact) ++mismatches;
    if (truth == 0x0F) ++left_only;  // the right foot lifted
    if (truth == 0xFF) ++both;
  });
  EXPECT_LT(worst, 2.0);
  EXPECT_GT(max_pitch, 6.0);  // the sequence did tilt the trunk: the check means something
  EXPECT_LE(mismatches, samples / 100);  // only a contact that changed between ODE's step and the read
  EXPECT_GT(left_only, 200);  // 3 s on one leg
  EXPECT_GT(both, 800);
  EXPECT_LT(rig.robot().trunk_tilt_from_vertical() * kDeg, 5.0);  // and it stood through it
  (void)max_roll;
}

TEST(Robot, OneSeedGivesTheSameLogByteForByteAndAnotherSeedDoesNot) {
  std::string logs[3];
  const uint64_t seeds[3] = {7, 7, 8};
  for (int i = 0; i < 3; ++i) {
    host::Options o = field("fumanoid2009", "scripted", 3.0);
    o.seed = seeds[i];
    o.pushes.push_back({2.0, {0.2, 0.1, 0.0}});
    o.log_path = ::testing::TempDir() + "robot_determinism_" + std::to_string(i) + ".csv";
    ASSERT_EQ(host::run_robot(o), 0);
    logs[i] = read_file(o.log_path);
    std::remove(o.log_path.c_str());
  }
  ASSERT_GT(logs[0].size(), 10000u);
  EXPECT_TRUE(logs[0] == logs[1]);
  EXPECT_FALSE(logs[0] == logs[2]);  // the seed reaches the noise models
}

std::vector<double> joint_angles(host::world::Robot& robot) {
  std::vector<double> a;
  for (std::size_t j = 1; j <= robot.joints(); ++j) a.push_back(robot.joint_angle(j));
  return a;
}

// Only the bus moves a joint: with torque on, a goal WRITE to the head tilt
// servo moves that joint and no other; the same packet with a bad checksum
// moves nothing.
TEST(Robot, OnlyAPacketToItsServoMovesAJoint) {
  host::Options o = field("fumanoid2009", "stand", 1.0);
  host::RobotRig rig(o);
  rig.world().start();
  host::Master master(rig.port());
  host::world::Robot& robot = rig.robot();
  std::vector<uint8_t> ids = rig.model().servo_ids();
  std::vector<uint8_t> goals, on(ids.size(), 1);
  for (std::size_t i = 0; i < ids.size(); ++i) goals.insert(goals.end(), {0x00, 0x02});  // 512
  auto n = static_cast<uint8_t>(ids.size());
  master.sync_write(30, 2, ids.data(), goals.data(), n);
  master.sync_write(24, 1, ids.data(), on.data(), n);
  rig.scheduler().run_until(rig.scheduler().now() + 1 * mcu::host::kS);
  std::vector<double> before = joint_angles(robot);
  const uint8_t head = 22;
  int head_joint = rig.model().joint_of_servo(head) - 1;
  const uint16_t goal = 512 + 68;  // 20 degrees
  // Corrupted: the checksum is off by one.
  std::vector<uint8_t> bad = {0xFF, 0xFF, head, 5, dxl::kWrite, 30, uint8_t(goal & 0xFF), uint8_t(goal >> 8), 0};
  uint8_t sum = 0;
  for (std::size_t i = 2; i + 1 < bad.size(); ++i) sum = static_cast<uint8_t>(sum + bad[i]);
  bad.back() = static_cast<uint8_t>(~sum + 1);
  rig.port().send(bad.data(), static_cast<uint8_t>(bad.size()));
  rig.scheduler().run_until(rig.scheduler().now() + 500 * mcu::host::kMs);
  EXPECT_NEAR(robot.joint_angle(static_cast<std::size_t>(head_joint + 1)), before[static_cast<std::size_t>(head_joint)],
              0.5 / kDeg);
  ASSERT_EQ(master.write_word(head, 30, goal), dxl::Result::kOk);
  rig.scheduler().run_until(rig.scheduler().now() + 1 * mcu::host::kS);
  std::vector<double> after = joint_angles(robot);
  for (std::size_t j = 0; j < after.size(); ++j) {
    if (static_cast<int>(j) == head_joint) {
      EXPECT_NEAR(after[j] * kDeg, host::models::counts_to_angle(goal) * kDeg, 1.5);
    } else {
      EXPECT_NEAR(after[j] * kDeg, before[j] * kDeg, 0.5) << "servo " << int(ids[j]);
    }
  }
}

}  // namespace
