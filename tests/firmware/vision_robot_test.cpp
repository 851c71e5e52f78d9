// The vision module on the simulated robot's bus (host/sim/robot_rig.hpp):
// vision_fw's host build at ID 200 on every robot's bus, its camera the
// robot's head camera rendered and shown to it. Its regions read over the
// bus through the results window equal the host region code's on the same
// render; two robots' modules see each their own robot's view; the
// attacker's brain takes every frame it sees over the bus; and the dxl tool
// reads the module's registers by name through robot_sim --pty.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "host/sim/robot_rig.hpp"
#include "host/sim/robot_run.hpp"
#include "host/vision/bus_regions.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/world/camera.hpp"
#include "host/world/robot_camera.hpp"
#include "support/child_process.hpp"
#include "support/region_keys.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"

namespace {

using mcu::host::kMs;
using region_keys::key;
using region_keys::keys;
using region_keys::sorted;
namespace reg = vision_fw::reg;

host::Options field_robot(double x, double y, double yaw_deg, double ball_x, double ball_y) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.start[0] = x, o.start[1] = y, o.start[2] = yaw_deg;
  o.ball[0] = ball_x, o.ball[1] = ball_y;
  return o;
}

// Robot k's head camera as the attacker's brain renders it (player_motion.cpp).
host::world::CameraFrame head_view(host::RobotRig& rig, std::size_t k, uint32_t seed) {
  host::world::CameraScene scene;
  scene.geometry = rig.world().field().geometry();
  rig.world().field().ball_position(scene.ball);
  host::world::CameraNoise noise;
  noise.seed = seed;
  return host::world::render(host::world::pinhole_camera(), host::world::camera_pose_of(rig.robot(k)), scene, noise);
}

bool has_ball(const std::vector<vision_fw::RegionResult>& regions) {
  for (const vision_fw::RegionResult& r : regions)
    if (r.object == vision_fw::kOrange && r.pixels >= 4) return true;
  return false;
}

// The module's regions of its last frame, read as the brain reads them.
host::vision::BusRegions read_module(host::RobotRig& rig, std::size_t k) {
  host::Master master(rig.port(k));
  return host::vision::read_bus_regions(master, host::RobotRig::kVisionId);
}

// The robot standing at the centre spot looking at +x, the ball 1.2 m
// ahead: before a render the module runs no frame; one render later its
// list over the bus is the host region code's of that render, region for
// region, the ball among them; a second render is the second frame.
TEST(RobotVision, TheModuleOnTheRobotsBusSeesTheBallAsTheRegionCodeDoes) {
  host::Options o = field_robot(0.0, 0.0, 0.0, 1.2, 0.0);
  host::RobotRig rig(o);
  rig.world().field().place_ball(o.ball[0], o.ball[1]);
  ASSERT_NE(rig.chip(host::RobotRig::kVisionId), nullptr);
  EXPECT_EQ(rig.devices(), 25u);  // 22 servos, the IMU and feet boards, the vision module
  rig.scheduler().run_until(rig.scheduler().now() + 20 * kMs);  // the boards' start-up
  host::Master master(rig.port());
  uint16_t model = 0;
  ASSERT_EQ(master.read_word(host::RobotRig::kVisionId, reg::model_number, model), dxl::Result::kOk);
  EXPECT_EQ(model, vision_fw::kModelNumber);
  uint8_t counter = 0xEE;
  ASSERT_EQ(master.read(host::RobotRig::kVisionId, reg::frame_counter, 1, &counter), dxl::Result::kOk);
  EXPECT_EQ(counter, 0) << "no frame before the first render";

  for (uint32_t render = 1; render <= 2; ++render) {
    SCOPED_TRACE("render " + std::to_string(render));
    const host::world::CameraFrame frame = head_view(rig, 0, render);
    const auto expected = sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4));
    ASSERT_TRUE(has_ball(expected)) << "the ball 1.2 m ahead is in the view";
    rig.show_camera(frame.stream);
    rig.scheduler().run_until(rig.scheduler().now() + 1 * kMs);  // the module's next tick takes the frame
    const host::vision::BusRegions got = read_module(rig, 0);
    ASSERT_EQ(got.result, dxl::Result::kOk);
    EXPECT_FALSE(got.torn);
    EXPECT_EQ(got.frame, render);
    const auto regions = sorted(got.regions);
    ASSERT_EQ(regions.size(), expected.size());
    for (std::size_t i = 0; i < regions.size(); ++i) EXPECT_EQ(key(regions[i]), key(expected[i])) << "region " << i;
  }
  EXPECT_THROW(rig.show_camera(std::vector<uint8_t>(100, 0)), std::invalid_argument);
  const host::vision::BusRegions after = read_module(rig, 0);
  EXPECT_EQ(after.frame, 2) << "a refused stream makes no frame";
}

// Two robots on the field, each with its own bus and module: robot 0 at
// the centre spot facing the ball, robot 1 beside the yellow goal facing
// the other way. Each module's list is its own robot's view (the region
// code on that robot's render), and the two lists differ: the feeds are
// the modules' own, not the process's.
TEST(RobotVision, TwoRobotsModulesEachSeeTheirOwnRobotsCamera) {
  host::Options o = field_robot(0.0, 0.0, 0.0, 1.2, 0.0);
  host::RobotRig rig(o, {{0.0, 0.0, 0.0}, {2.0, 1.0, 3.14159265358979323846}});
  rig.world().field().place_ball(o.ball[0], o.ball[1]);
  ASSERT_EQ(rig.robots(), 2u);
  EXPECT_NE(rig.chip(host::RobotRig::kVisionId, 0), rig.chip(host::RobotRig::kVisionId, 1));
  rig.scheduler().run_until(rig.scheduler().now() + 20 * kMs);
  std::vector<vision_fw::RegionResult> expected[2];
  for (std::size_t k = 0; k < 2; ++k) {
    const host::world::CameraFrame frame = head_view(rig, k, 7);
    expected[k] = sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4));
    rig.show_camera(frame.stream, k);
  }
  ASSERT_NE(keys(expected[0]), keys(expected[1])) << "the two views must differ for the test to mean something";
  EXPECT_TRUE(has_ball(expected[0]));
  rig.scheduler().run_until(rig.scheduler().now() + 1 * kMs);
  for (std::size_t k = 0; k < 2; ++k) {
    SCOPED_TRACE("robot " + std::to_string(k));
    const host::vision::BusRegions got = read_module(rig, k);
    ASSERT_EQ(got.result, dxl::Result::kOk);
    EXPECT_FALSE(got.torn);
    EXPECT_EQ(got.frame, 1) << "one render, one frame, on each robot's own module";
    EXPECT_EQ(keys(sorted(got.regions)), keys(expected[k]));
  }
}

// The attacker's brain in its loop (robot_sim --controller attacker): every
// render goes to the module and comes back over the bus as a frame (the
// host build answers at once: no poll unanswered, none torn), the ball in
// most of them, and the bus carries the module's traffic.
TEST(RobotVision, TheAttackersFramesComeOverTheBus) {
  host::Options o = field_robot(1.6, 0.1, 0.0, 2.2, 0.0);
  o.controller = "attacker";
  o.start_given = o.ball_given = true;
  o.duration_s = 3.0;
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_EQ(r.vision_renders, 31u);  // 0, 0.1, ... 3.0 s
  // The last render's frame is read at the end of its period; its regions
  // go to the world model at the next one, after the run.
  EXPECT_EQ(r.frames, r.vision_renders - 1);
  EXPECT_EQ(r.vision_unanswered, 0u);
  EXPECT_EQ(r.vision_torn, 0u);
  EXPECT_GT(r.frames_with_ball, r.frames / 2) << "the ball 0.6 m ahead";
  EXPECT_EQ(r.failed_transactions, 0u);
}

// The module through robot_sim --pty by name, as a user reads it with dxl:
// its model, its LUT valid (the built-in one), no frame with no render,
// the camera's registers.
TEST(RobotVision, DxlReadsTheModulesRegistersByNameThroughThePty) {
  child::ChildProcess sim;
  std::string error;
  ASSERT_TRUE(sim.start_robot_sim({"--robot", "fumanoid2009", "--pty", "--duration", "30"}, error)) << error;
  const std::string port = sim.wait_for_pty(std::chrono::milliseconds(10000), error);
  ASSERT_FALSE(port.empty()) << error;
  auto dxl = [&](const std::vector<std::string>& args) {
    std::string command = child::host_dir() + "/dxl --port " + port;
    for (const std::string& a : args) command += " " + a;
    std::string out;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr) return std::string("popen failed");
    char buffer[256];
    while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
    int status = pclose(pipe);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) out += "(exit " + std::to_string(WEXITSTATUS(status)) + ")";
    return out;
  };
  EXPECT_EQ(dxl({"read", "200", "model_number"}), "id 200 model_number 20738\n");  // 0x5102
  EXPECT_EQ(dxl({"read", "200", "lut_status"}), "id 200 lut_status 1\n");
  EXPECT_EQ(dxl({"read", "200", "frame_counter"}), "id 200 frame_counter 0\n");
  const std::string dump = dxl({"dump", "200"});
  EXPECT_NE(dump.find("FUmanoid vision module (vision_fw)"), std::string::npos) << dump;
  EXPECT_NE(dump.find("result_count"), std::string::npos) << dump;
  EXPECT_EQ(dxl({"write", "200", "min_pixels", "9"}), "id 200 ok\n");
  EXPECT_EQ(dxl({"read", "200", "min_pixels"}), "id 200 min_pixels 9\n");
  // No edge clustering in this image: refused, nothing changed.
  EXPECT_NE(dxl({"write", "200", "algorithm", "2"}).find("(exit"), std::string::npos);
  EXPECT_EQ(dxl({"read", "200", "algorithm"}), "id 200 algorithm 0\n");
  // The camera's register file is on the module's TWI (robot_rig): the
  // start-up table was acknowledged (3 would be no answer), and a register
  // asked for comes back: brightness, its reset value 0x80.
  EXPECT_EQ(dxl({"read", "200", "camera_status"}), "id 200 camera_status 0\n");
  EXPECT_EQ(dxl({"write", "200", "camera_register", "6"}), "id 200 ok\n");
  std::string status_line;
  for (int i = 0; i < 40; ++i) {  // served between frames: within a frame's time
    status_line = dxl({"read", "200", "camera_status"});
    if (status_line == "id 200 camera_status 0\n") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(status_line, "id 200 camera_status 0\n");
  EXPECT_EQ(dxl({"read", "200", "camera_value"}), "id 200 camera_value 128\n");
  sim.signal(SIGTERM);
  int status = 0;
  EXPECT_TRUE(sim.wait_for_exit(std::chrono::milliseconds(5000), status));
}

}  // namespace
