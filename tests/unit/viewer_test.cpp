// The viewer's parts (host/view): the scene log read back and refused when
// broken, body orientations through quaternions, and rendered frames looked
// at pixel by pixel: the ball, the trunk, the lines, the carpet, the sky,
// and the robot's camera inset with its vision regions.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "host/view/png.hpp"
#include "host/view/render_scene.hpp"
#include "host/view/scene_log.hpp"

namespace {

using namespace host::view;
namespace world = host::world;

constexpr double kPi = 3.14159265358979323846;

// The model standing at the origin, every body at its standing centre.
SceneFrame standing_frame(const world::RobotModel& model, double ball_x, double ball_y) {
  SceneFrame f;
  f.ball[0] = ball_x, f.ball[1] = ball_y, f.ball[2] = 0.0325;
  for (const world::BodySpec& b : model.bodies) {
    BodyPose p;
    p.position[0] = b.centre.x, p.position[1] = b.centre.y, p.position[2] = b.centre.z;
    f.bodies.push_back(p);
  }
  return f;
}

std::string temp_path(const char* name) { return "/tmp/viewer_test_" + std::to_string(getpid()) + "_" + name; }

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

bool greenish(Colour c) { return c.g > c.r + 30 && c.g > c.b + 30; }
bool whitish(Colour c) { return c.r > 170 && c.g > 170 && c.b > 170; }
bool orangeish(Colour c) { return c.r > 120 && c.r > c.g + 40 && c.g > c.b; }

TEST(SceneLog, QuaternionsKeepEveryOrientation) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int k = 0; k < 200; ++k) {
    // R = Rz(a) Ry(b) Rx(c), including turns near 180 degrees (negative trace).
    double a = angle(rng), b = angle(rng) / 2, c = angle(rng);
    if (k == 0) a = kPi, b = 0, c = 0;
    if (k == 1) a = 0, b = 0, c = kPi;
    double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c), sc = std::sin(c);
    world::Pose p{{0.1, 0.2, 0.3},
                  {ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc, sa * cb, sa * sb * sc + ca * cc,
                   sa * sb * cc - ca * sc, -sb, cb * sc, cb * cc}};
    double back[9];
    rotation_of(body_pose_of(p).q, back);
    for (int i = 0; i < 9; ++i) ASSERT_NEAR(back[i], p.rotation[i], 1e-9) << "case " << k << " element " << i;
  }
}

TEST(SceneLog, ReadsWhatTheWriterFormatWrites) {
  std::string path = temp_path("good.scene");
  write_file(path,
             "# fumanoid scene log 1\n# robot fumanoid2009\n"
             "time_s,ball_x,ball_y,ball_z,trunk_x,trunk_y,trunk_z,trunk_qw,trunk_qx,trunk_qy,trunk_qz\n"
             "0.00,0.5,0,0.0325,0,0,0.4,1,0,0,0\n"
             "0.02,0.6,0.1,0.0325,0.01,0,0.4,0.7071068,0,0,0.7071068\n");
  SceneLog log;
  std::string error;
  ASSERT_TRUE(read_scene_log(path, log, error)) << error;
  EXPECT_EQ(log.robot, "fumanoid2009");
  ASSERT_EQ(log.bodies.size(), 1u);
  EXPECT_EQ(log.bodies[0], "trunk");
  ASSERT_EQ(log.frames.size(), 2u);
  EXPECT_DOUBLE_EQ(log.frames[1].ball[0], 0.6);
  EXPECT_NEAR(log.frames[1].bodies[0].q[3], 0.7071068, 1e-7);
  EXPECT_EQ(frame_at(log, 0.01), &log.frames[0]);
  EXPECT_EQ(frame_at(log, 5.0), &log.frames[1]);
  EXPECT_EQ(frame_at(log, -1.0), &log.frames[0]);
  std::remove(path.c_str());
}

TEST(SceneLog, BrokenFilesAreRefusedWithTheLineAndTheReason) {
  const std::string head =
      "# fumanoid scene log 1\n# robot fumanoid2009\n"
      "time_s,ball_x,ball_y,ball_z,trunk_x,trunk_y,trunk_z,trunk_qw,trunk_qx,trunk_qy,trunk_qz\n";
  struct Case {
    std::string text, says;
  } cases[] = {
      {"time,x\n", ":1: not a scene log"},
      {"# fumanoid scene log 1\nrobot\n", ":2: no '# robot NAME' line"},
      {"# fumanoid scene log 1\n# robot x\ntime_s,ball_x,ball_y,ball_z,a,b\n", ":3: a header of"},
      {head + "0,0.5,0,0.03,0,0,0.4,1,0,0\n", ":4: 10 columns, the header has 11"},
      {head + "0,0.5,zero,0.03,0,0,0.4,1,0,0,0\n", ":4: column 3: not a number"},
      {head + "0,0.5,0,0.03,0,0,0.4,1,0,0,0\n-1,0.5,0,0.03,0,0,0.4,1,0,0,0\n", ":5: time goes backwards"},
      {head + "0,0.5,0,0.03,0,0,0.4,0,0,0,0\n", ":4: body trunk: not a unit quaternion"},
      {head, "no frames"},
  };
  std::string path = temp_path("bad.scene");
  for (const Case& c : cases) {
    write_file(path, c.text);
    SceneLog log;
    std::string error;
    EXPECT_FALSE(read_scene_log(path, log, error)) << c.text;
    EXPECT_NE(error.find(c.says), std::string::npos) << "got: " << error << "\nwant: " << c.says;
  }
  std::remove(path.c_str());
  SceneLog log;
  std::string error;
  EXPECT_FALSE(read_scene_log(temp_path("missing.scene"), log, error));
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;
}

class RenderedFrame : public ::testing::Test {
 protected:
  void SetUp() override {
    model = world::fumanoid2009();
    frame = standing_frame(model, 0.5, 0.3);
    options.follow_robot = false;
    options.camera_inset = false;
    options.camera.eye[0] = 1.5, options.camera.eye[1] = -1.0, options.camera.eye[2] = 1.0;
    options.camera.target[0] = 0.3, options.camera.target[1] = 0.3, options.camera.target[2] = 0.2;
  }
  Colour pixel_at(const Image& image, double x, double y, double z) {
    Raster r(options.width, options.height, options.camera, Colour{});
    double p[3] = {x, y, z}, u = 0, v = 0;
    EXPECT_TRUE(r.project(p, u, v));
    EXPECT_TRUE(u >= 0 && v >= 0 && u < image.width && v < image.height) << u << ", " << v;
    return image.at(static_cast<int>(u), static_cast<int>(v));
  }
  world::RobotModel model;
  SceneFrame frame;
  ViewOptions options;
  world::FieldGeometry field;
};

TEST_F(RenderedFrame, ShowsTheBallTheTrunkTheLinesTheCarpetAndTheSky) {
  Image image = render_frame(model, frame, field, options);
  ASSERT_EQ(image.width, options.width);
  ASSERT_EQ(image.height, options.height);
  EXPECT_TRUE(orangeish(pixel_at(image, 0.5, 0.3, 0.0325))) << "the ball";
  Colour trunk = pixel_at(image, model.bodies[0].centre.x, model.bodies[0].centre.y, model.bodies[0].centre.z);
  EXPECT_TRUE(trunk.r < 100 && trunk.g < 100 && std::abs(trunk.r - trunk.b) < 30) << "the trunk, dark grey";
  EXPECT_TRUE(whitish(pixel_at(image, 0.0, 1.2, 0.0))) << "the halfway line";
  EXPECT_TRUE(whitish(pixel_at(image, 0.6, 0.0, 0.0))) << "the centre circle";
  EXPECT_TRUE(greenish(pixel_at(image, 1.0, 1.0, 0.0))) << "the carpet";
  Colour sky = image.at(options.width / 2, 2);
  EXPECT_TRUE(sky == (Colour{150, 160, 175})) << "the sky";
  // The ball moved is drawn where it went.
  frame.ball[0] = 1.0, frame.ball[1] = 0.8;
  Image moved = render_frame(model, frame, field, options);
  EXPECT_FALSE(orangeish(pixel_at(moved, 0.5, 0.3, 0.0325)));
  EXPECT_TRUE(orangeish(pixel_at(moved, 1.0, 0.8, 0.0325)));
}

TEST_F(RenderedFrame, TheCameraInsetShowsTheGoalAheadWithItsRegions) {
  size_t regions = 0;
  Image inset = robot_camera_image(model, frame, field, world::Lens::kPinhole, &regions);
  EXPECT_EQ(inset.width, 160);
  EXPECT_EQ(inset.height, 120);
  EXPECT_GE(regions, 1u);
  int yellow = 0, boxes = 0;
  for (Colour c : inset.pixels) {
    yellow += c == goal_colour(true);
    boxes += c == region_box_colour();
  }
  EXPECT_GT(yellow, 200) << "the yellow goal is ahead of a robot facing +x";
  EXPECT_GT(boxes, 50) << "its regions are outlined";
  options.camera_inset = true;
  Image with = render_frame(model, frame, field, options);
  int magenta = 0;
  for (Colour c : with.pixels) magenta += c == region_box_colour();
  EXPECT_GE(magenta, boxes * 2) << "the inset is drawn at twice its size";
}

TEST(Png, WritesAndReadsBackEveryPixel) {
  Image image(37, 21, Colour{1, 2, 3});
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      image.at(x, y) = Colour{static_cast<uint8_t>(x * 7), static_cast<uint8_t>(y * 11), static_cast<uint8_t>(x ^ y)};
  std::string path = temp_path("round.png"), error;
  ASSERT_TRUE(write_png(path, image, error)) << error;
  Image back;
  ASSERT_TRUE(read_png(path, back, error)) << error;
  ASSERT_EQ(back.width, image.width);
  ASSERT_EQ(back.height, image.height);
  EXPECT_TRUE(back.pixels == image.pixels);
  std::remove(path.c_str());
  EXPECT_FALSE(write_png("/nonexistent/dir/x.png", image, error));
  write_file(path, "not a png");
  EXPECT_FALSE(read_png(path, back, error));
  std::remove(path.c_str());
}

}  // namespace
