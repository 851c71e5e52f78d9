// The 2009 FUmanoid with all 24 of its devices as the real AVR images in
// simavr: the scripted sequence's squat and lean, commanded only by
// packets. This run found three firmware faults the host build hid (a
// sensor misread after a long packet, an overheating shutdown from it, a
// 16-bit literal in the IMU filter): it stays.
#include <gtest/gtest.h>

#include "host/sim/robot_rig.hpp"
#include "host/sim/robot_run.hpp"
#include "host/vision/bus_regions.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/world/camera.hpp"
#include "host/world/robot_camera.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"
#include "support/region_keys.hpp"

namespace {

TEST(SimavrRobot, SquatsAndLeansWithEveryDeviceInSimavr) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.script = "scripted";
  o.duration_s = 9.0;  // stand, squat 25 deg, lean 8 deg, back
  o.backend = host::Backend::kSimavr;
  o.walk_set = "width=0";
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
// On the narrow walk (width=0), unlike there: in simavr the vision's
// frames take 300 ms and mix two of the camera's, the approach ends with
// the ball 4-5 cm off the foot's line (on the right foot's centre, where
// the kick lines it up over the inner edge), the sole rides up onto it and
// the robot falls (docs/playing.md, "The kick"); narrow, the line is 1.5
// cm off the middle and it scores.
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
  o.walk_set = "width=0";
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_TRUE(r.scored) << "ball at " << r.ball_end[0] << "," << r.ball_end[1];
  EXPECT_EQ(r.falls, 0u);
  EXPECT_LT(r.time_to_score_s, 20.0);
  EXPECT_EQ(r.failed_transactions, 0u);
  EXPECT_EQ(r.bus_errors, 0u);
}

// The real vision_fw image on the robot's bus (robot_rig.hpp), its camera
// part showing the robot's head camera rendered with the ball 1.2 m ahead:
// the frame after the render was latched, read over the bus through the
// window (a master retrying across a frame: the module answers between
// lines), equals the host region code's on that render, region for region.
// No other traffic on the bus here: under the attacker's it loses lines
// (docs/vision_fw.md, "On the robot's bus").
TEST(SimavrRobot, TheVisionModuleOnTheRobotsBusSeesItsRenderAsTheHostBuildDoes) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.backend = host::Backend::kSimavr;
  host::RobotRig rig(o);
  rig.world().field().place_ball(1.2, 0.0);
  host::world::CameraScene scene;
  scene.geometry = rig.world().field().geometry();
  rig.world().field().ball_position(scene.ball);
  host::world::CameraNoise noise;
  noise.seed = 3;
  const host::world::CameraFrame frame =
      host::world::render(host::world::pinhole_camera(), host::world::camera_pose_of(rig.robot()), scene, noise);
  const auto expected = region_keys::sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4));
  rig.show_camera(frame.stream);
  host::Master master(rig.port());
  master.timeout_us = 2000;
  master.retries = 80;
  // Two frames end after the render: the second began after the latch.
  uint8_t start = 0;
  ASSERT_EQ(master.read(host::RobotRig::kVisionId, vision_fw::reg::frame_counter, 1, &start), dxl::Result::kOk);
  uint8_t now = start;
  for (int i = 0; i < 200 && static_cast<uint8_t>(now - start) < 2; ++i) {
    rig.scheduler().run_until(rig.scheduler().now() + 5 * mcu::host::kMs);
    ASSERT_EQ(master.read(host::RobotRig::kVisionId, vision_fw::reg::frame_counter, 1, &now), dxl::Result::kOk);
  }
  ASSERT_EQ(static_cast<uint8_t>(now - start), 2) << "two frames in a second";
  const host::vision::BusRegions got = host::vision::read_bus_regions(master, host::RobotRig::kVisionId);
  ASSERT_EQ(got.result, dxl::Result::kOk);
  EXPECT_FALSE(got.torn);
  const auto regions = region_keys::sorted(got.regions);
  ASSERT_EQ(regions.size(), expected.size());
  for (std::size_t i = 0; i < regions.size(); ++i)
    EXPECT_EQ(region_keys::key(regions[i]), region_keys::key(expected[i])) << "region " << i;
  bool ball = false;
  for (const vision_fw::RegionResult& r : got.regions) ball = ball || r.object == vision_fw::kOrange;
  EXPECT_TRUE(ball);
  uint8_t late = 0xEE;
  ASSERT_EQ(master.read(host::RobotRig::kVisionId, vision_fw::reg::late_lines, 1, &late), dxl::Result::kOk);
  EXPECT_EQ(late, 0);
}
