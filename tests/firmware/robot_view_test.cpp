// The viewer as a user runs it: robot_sim writes a scene log of the robot
// standing on the field, robot_view renders its last frame headless to a
// PNG, and the test looks at that picture. Bad command lines exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "host/view/png.hpp"
#include "host/view/raster.hpp"
#include "support/child_process.hpp"

namespace {

using std::chrono::milliseconds;

int run(const std::string& binary, const std::vector<std::string>& args, std::string* err = nullptr) {
  child::ChildProcess p;
  std::string error;
  if (!p.start(child::host_dir() + "/" + binary, args, error)) {
    ADD_FAILURE() << error;
    return -1;
  }
  int status = 0;
  if (!p.wait_for_exit(milliseconds(60000), status)) {
    p.signal(SIGKILL);
    p.wait_for_exit(milliseconds(2000), status);
    ADD_FAILURE() << p.command_line() << ": still running after 60 s";
  }
  if (err) *err = p.stderr_text();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RobotView, RendersTheLastFrameOfARobotSimRun) {
  std::string stem = "/tmp/robot_view_test_" + std::to_string(getpid());
  std::string scene = stem + ".scene", png = stem + ".png", err;
  ASSERT_EQ(run("robot_sim", {"--robot", "fumanoid2009", "--script", "stand", "--duration", "1", "--scene", scene}, &err),
            0)
      << err;
  // Eye and target fixed, looking at the robot's trunk (about 0.4 m up) from the front right.
  ASSERT_EQ(run("robot_view", {"--scene", scene, "--png", png, "--size", "320x240", "--fixed", "--eye", "1.0,-0.8,0.7",
                               "--look", "0,0,0.4", "--no-inset"},
                &err),
            0)
      << err;
  host::view::Image image;
  std::string error;
  ASSERT_TRUE(host::view::read_png(png, image, error)) << error;
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  host::view::Colour centre = image.at(160, 120);  // the trunk, dark grey
  EXPECT_TRUE(centre.r < 100 && centre.g < 100 && centre.b < 110) << int(centre.r) << " " << int(centre.g) << " "
                                                                   << int(centre.b);
  host::view::Colour floor = image.at(100, 175);  // the carpet inside the centre circle
  EXPECT_TRUE(floor.g > floor.r + 30) << int(floor.r) << " " << int(floor.g) << " " << int(floor.b);
  std::remove(scene.c_str());
  std::remove(png.c_str());
}

TEST(RobotView, BadCommandLinesExitWith2AndBadFilesWith1) {
  const std::vector<std::vector<std::string>> bad = {
      {},
      {"--scene", "x.scene"},
      {"--png", "x.png"},
      {"--scene", "x", "--png", "y", "--size", "10x10"},
      {"--scene", "x", "--png", "y", "--eye", "1,2"},
      {"--scene", "x", "--png", "y", "--at", "-1"},
      {"--scene", "x", "--png", "y", "--at", "1", "--follow"},
      {"--scene", "x", "--png", "y", "--lens", "tele"},
      {"--scene", "x", "--png", "y", "--bogus"},
  };
  for (const auto& args : bad) {
    std::string line, err;
    for (const std::string& a : args) line += a + " ";
    EXPECT_EQ(run("robot_view", args, &err), 2) << line;
    EXPECT_NE(err.find("robot_view: "), std::string::npos) << line << ": " << err;
  }
  std::string err;
  EXPECT_EQ(run("robot_view", {"--scene", "/nonexistent.scene", "--png", "/tmp/x.png"}, &err), 1);
  EXPECT_NE(err.find("/nonexistent.scene"), std::string::npos) << err;
}

}  // namespace
