// host/vision/lut_calibration and tools/lut_tool: a LUT learnt from
// labelled frames classifies another view of the field, picked colours
// land in their codes, and bad input is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "host/vision/frame_regions.hpp"
#include "host/vision/image_file.hpp"
#include "host/vision/lut_calibration.hpp"
#include "host/world/camera.hpp"
#include "vision_fw/colour_lut.hpp"
#include "support/child_process.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

host::world::CameraFrame view(double x, double y, double yaw_deg, double pitch_deg, uint32_t seed) {
  host::world::CameraScene scene;
  scene.ball[0] = x + 1.0 * std::cos(yaw_deg * kDeg), scene.ball[1] = y + 1.0 * std::sin(yaw_deg * kDeg);
  scene.ball[2] = scene.geometry.ball_diameter / 2;
  host::world::CameraNoise noise;
  noise.seed = seed;
  return host::world::render(host::world::pinhole_camera(),
                             host::world::camera_looking(x, y, 0.57, yaw_deg * kDeg, pitch_deg * kDeg), scene, noise);
}

TEST(VisionLutCalibration, LearntFromOneViewClassifiesAnother) {
  host::vision::LutBuilder builder;
  host::world::CameraFrame train = host::vision::busy_field_frame(1);
  builder.add_labels(train.stream, train.truth);
  host::world::CameraFrame train2 = view(-1.0, 0.0, 180, 15, 3);  // the blue goal
  builder.add_labels(train2.stream, train2.truth);
  EXPECT_GT(builder.labelled_pixels(), 20000u);
  // No growing: the hall (class 0) is not labelled, so grown codes take
  // the mixed chroma at the goal's edge against it for orange (2 steps: a
  // 20-pixel orange region on the crossbar).
  vision_fw::Lut lut = builder.build(host::vision::empty_lut(), 2, 0);
  EXPECT_GT(host::vision::label_accuracy(lut, train.stream, train.truth), 0.97);
  // Another view, another noise: the ball 1 m ahead, the yellow goal.
  host::world::CameraFrame test = view(-1.0, 0.0, 0, 20, 7);
  double learnt = host::vision::label_accuracy(lut, test.stream, test.truth);
  double builtin = host::vision::label_accuracy(vision_fw::kDefaultLut, test.stream, test.truth);
  std::printf("labelled pixels classified right: learnt LUT %.4f, built-in LUT %.4f\n", learnt, builtin);
  EXPECT_GT(learnt, 0.95);
  auto regions = host::vision::stream_regions(test.stream, lut, 4);
  int balls = 0;
  double u, v;
  ASSERT_TRUE(host::world::project(host::world::pinhole_camera(),
                                   host::world::camera_looking(-1.0, 0.0, 0.57, 0, 20 * kDeg),
                                   std::array<double, 3>{0.0, 0.0, 0.0325}.data(), u, v));
  for (const auto& r : regions) {
    if (r.object != vision_fw::kOrange || r.pixels < 20) continue;
    ++balls;
    EXPECT_NEAR(r.centroid_x, u, 2.0);
    EXPECT_NEAR(r.centroid_y, v, 2.0);
  }
  EXPECT_EQ(balls, 1);
}

TEST(VisionLutCalibration, PickedColoursAndVoteThresholds) {
  host::vision::LutBuilder builder;
  const uint8_t orange[3] = {255, 110, 0};  // BT.601: Y 137, Cr 200, Cb 58 -> nibbles 8, 12, 3
  builder.add_colour(orange, 1, 4);
  vision_fw::Lut lut = builder.build(host::vision::empty_lut());
  EXPECT_EQ(lut.entry[vision_fw::colour_code(8, 12, 3)], 1);
  EXPECT_EQ(lut.entry[vision_fw::colour_code(6, 5, 6)], 0);
  int picked = 0;
  for (uint8_t c : lut.entry) picked += c == 1;
  EXPECT_GE(picked, 1);
  EXPECT_LE(picked, 8);  // +-4 around 137, 200, 58 reaches at most 2 cells an axis
  // One vote is below min_votes 2; over the built-in base the code keeps its class.
  std::vector<uint8_t> stream(120 * 320, 0), classes(160 * 120, 0);
  stream[0] = 3, stream[1] = 8, stream[2] = 12;  // pixel (0, 0): Y 8, Cr 12, Cb 3
  classes[0] = 7;
  host::vision::LutBuilder one;
  one.add_labels(stream, classes);
  EXPECT_EQ(one.build(vision_fw::kDefaultLut, 2).entry[vision_fw::colour_code(8, 12, 3)],
            vision_fw::kDefaultLut.entry[vision_fw::colour_code(8, 12, 3)]);
  EXPECT_EQ(one.build(vision_fw::kDefaultLut, 1).entry[vision_fw::colour_code(8, 12, 3)], 7);
  // Growing reaches the neighbours one nibble away, not two.
  vision_fw::Lut grown = one.build(host::vision::empty_lut(), 1, 1);
  EXPECT_EQ(grown.entry[vision_fw::colour_code(9, 12, 3)], 7);
  EXPECT_EQ(grown.entry[vision_fw::colour_code(8, 12, 4)], 7);
  EXPECT_EQ(grown.entry[vision_fw::colour_code(10, 12, 3)], 0);
  EXPECT_THROW(one.add_labels(std::vector<uint8_t>(10), classes), host::vision::ImageError);
}

using child::ToolRun;
ToolRun tool(const std::string& name, const std::string& args) { return child::run_tool(name, args); }

// An image (PPM) of a view and its truth as a mask (the class in red).
void write_example(const host::world::CameraFrame& f, const std::string& image, const std::string& mask) {
  for (int pass = 0; pass < 2; ++pass) {
    std::FILE* out = std::fopen((pass ? mask : image).c_str(), "wb");
    ASSERT_TRUE(out);
    std::fprintf(out, "P6\n160 120\n255\n");
    for (int i = 0; i < 160 * 120; ++i) {
      host::world::Rgb c = host::world::nominal_rgb(f.truth[i]);
      uint8_t px[3] = {c.r, c.g, c.b};
      if (pass) px[0] = px[1] = px[2] = f.truth[i];
      std::fwrite(px, 1, 3, out);
    }
    std::fclose(out);
  }
}

TEST(VisionLutTool, MasksToAFileVisionRunUses) {
  std::string dir = ::testing::TempDir();
  write_example(host::vision::busy_field_frame(1), dir + "lt_image.ppm", dir + "lt_mask.ppm");
  ToolRun built = tool("lut_tool", "--out " + dir + "lt.lut --base empty --image " + dir + "lt_image.ppm --mask " +
                                       dir + "lt_mask.ppm --grow 1 --colour 8:200,0,200:8");
  ASSERT_EQ(built.status, 0) << "is build/host/lut_tool built? (make tools)";
  EXPECT_NE(built.out.find("\"labelled_right\": 1.0000"), std::string::npos) << built.out;
  EXPECT_NE(built.out.find("\"8\": "), std::string::npos) << built.out;
  vision_fw::Lut lut = host::vision::read_lut(dir + "lt.lut");
  // The nominal orange's code is the ball's.
  EXPECT_EQ(lut.entry[vision_fw::colour_code(8, 12, 3)], 1);
  ToolRun run = tool("vision_run", "--image " + dir + "lt_image.ppm --lut " + dir + "lt.lut");
  ASSERT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("{\"object\": 1, "), std::string::npos) << run.out;
  for (const char* args : {"", "--out x.lut", "--out x.lut --mask m.ppm", "--out x.lut --image i.ppm",
                           "--out x.lut --colour 0:1,2,3", "--out x.lut --colour 1:1,2", "--out x.lut --grow 99 --colour 1:1,2,3",
                           "--base other --out x.lut --colour 1:1,2,3"})
    EXPECT_EQ(tool("lut_tool", args).status, 2) << args;
  EXPECT_EQ(tool("lut_tool", "--out " + dir + "x.lut --image " + dir + "lt_image.ppm --mask /nonexistent.ppm").status, 1);
}

}  // namespace
