// The 2009 FUmanoid with all 24 of its devices as the real AVR images in
// simavr: the scripted sequence's squat and lean, commanded only by
// packets. This run found three firmware faults the host build hid (a
// sensor misread after a long packet, an overheating shutdown from it, a
// 16-bit literal in the IMU filter): it stays.
#include <gtest/gtest.h>

#include "host/sim/robot_run.hpp"

namespace {

TEST(SimavrRobot, SquatsAndLeansWithEveryDeviceInSimavr) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.script = "scripted";
  o.duration_s = 9.0;  // stand, squat 25 deg, lean 8 deg, back
  o.backend = host::Backend::kSimavr;
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_FALSE(r.fell);
  EXPECT_GT(r.max_trunk_tilt_deg, 6.0);  // it did lean: the servos took their goals
  EXPECT_LT(r.max_trunk_tilt_deg, 20.0);
  EXPECT_LT(r.max_imu_error_deg, 2.0);
  EXPECT_EQ(r.foot_contact_mismatches, 0u);
  EXPECT_EQ(r.failed_transactions, 0u);
  EXPECT_EQ(r.bus_errors, 0u);
}

}  // namespace

// The attacker (docs/playing.md) with its 22 servos and both IO boards as
// the real images: the ball 0.8 m before the yellow goal, the robot 0.6 m
// behind it, as tests/firmware/play_robot_test.cpp on the host build. The
// walk's reads and the SYNC_WRITE of every period meet the real firmware.
TEST(SimavrRobot, TheAttackerScoresWithEveryDeviceInSimavr) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.controller = "attacker";
  o.start[0] = 1.6, o.start[1] = 0.1, o.start[2] = 0;
  o.start_given = true;
  o.ball[0] = 2.2, o.ball[1] = 0.0;
  o.ball_given = true;
  o.duration_s = 20.0;
  o.backend = host::Backend::kSimavr;
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_TRUE(r.scored) << "ball at " << r.ball_end[0] << "," << r.ball_end[1];
  EXPECT_EQ(r.falls, 0u);
  EXPECT_LT(r.time_to_score_s, 20.0);
  EXPECT_EQ(r.failed_transactions, 0u);
  EXPECT_EQ(r.bus_errors, 0u);
}
