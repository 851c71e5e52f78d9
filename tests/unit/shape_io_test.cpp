// shape_run's inputs (host/shape/image, run_options): PPM and PNG read and
// written, and every bad file or argument an error that says what is wrong.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "host/shape/image.hpp"
#include "host/shape/overlay.hpp"
#include "host/shape/report_json.hpp"
#include "host/shape/run_options.hpp"

namespace {

using namespace host::shape;

std::string temp_path(const char* name) { return testing::TempDir() + "shape_io_" + name; }

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

RgbImage gradient_image(int w, int h) {
  RgbImage im;
  im.width = w, im.height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) im.rgb.insert(im.rgb.end(), {uint8_t(x * 7), uint8_t(y * 13), uint8_t(x ^ y)});
  return im;
}

std::string error_of(const std::string& path) {
  try {
    read_image(path);
  } catch (const ImageError& e) {
    return e.what();
  }
  return "";
}

TEST(ShapeIo, PngAndPpmRoundTrip) {
  const RgbImage im = gradient_image(37, 23);
  write_png(temp_path("a.png"), im);
  const RgbImage back = read_image(temp_path("a.png"));
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, im.rgb);
  std::string ppm = "P6\n# a comment\n37 23\n255\n" + std::string(im.rgb.begin(), im.rgb.end());
  write_bytes(temp_path("a.ppm"), ppm);
  EXPECT_EQ(read_image(temp_path("a.ppm")).rgb, im.rgb);
}

TEST(ShapeIo, LumaIsBt601) {
  RgbImage im;
  im.width = 3, im.height = 1;
  im.rgb = {255, 0, 0, 0, 255, 0, 255, 255, 255};
  const GreyImage g = luma_of(im);
  EXPECT_EQ(g.value, (std::vector<uint8_t>{76, 149, 255}));  // 0.299, 0.587, 0.114 of 255, truncated
}

TEST(ShapeIo, BadFilesSayWhatIsWrong) {
  EXPECT_NE(error_of(temp_path("missing.ppm")).find("cannot open"), std::string::npos);
  write_bytes(temp_path("text.txt"), "hello world");
  EXPECT_NE(error_of(temp_path("text.txt")).find("neither a binary PPM"), std::string::npos);
  write_bytes(temp_path("short.ppm"), "P6\n4 4\n255\nabc");
  EXPECT_NE(error_of(temp_path("short.ppm")).find("truncated"), std::string::npos);
  write_bytes(temp_path("max.ppm"), "P6\n4 4\n65535\n");
  EXPECT_NE(error_of(temp_path("max.ppm")).find("maxval"), std::string::npos);
  write_bytes(temp_path("huge.ppm"), "P6\n99999999 4\n255\n");
  EXPECT_NE(error_of(temp_path("huge.ppm")).find("width"), std::string::npos);
  write_bytes(temp_path("zero.ppm"), "P6\n0 4\n255\n");
  EXPECT_NE(error_of(temp_path("zero.ppm")).find("empty"), std::string::npos);
  // A PNG signature and then garbage; a good PNG cut in half.
  write_bytes(temp_path("bad.png"), std::string("\x89PNG\r\n\x1a\n", 8) + "garbage garbage garbage");
  EXPECT_NE(error_of(temp_path("bad.png")).find("bad PNG"), std::string::npos);
  write_png(temp_path("b.png"), gradient_image(64, 64));
  std::ifstream in(temp_path("b.png"), std::ios::binary);
  std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  write_bytes(temp_path("cut.png"), whole.substr(0, whole.size() / 2));
  EXPECT_NE(error_of(temp_path("cut.png")).find("bad PNG"), std::string::npos);
  EXPECT_THROW(write_png("/nonexistent-dir/x.png", gradient_image(4, 4)), ImageError);
  EXPECT_THROW(write_png(temp_path("e.png"), RgbImage{}), ImageError);
}

// Bytes of good files flipped, cut and grown at random: every read either
// succeeds with a consistent image or throws ImageError (ASan and UBSan
// watch the rest).
TEST(ShapeIo, MutatedFilesNeverCrash) {
  write_png(temp_path("m.png"), gradient_image(40, 30));
  std::ifstream in(temp_path("m.png"), std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const RgbImage im = gradient_image(40, 30);
  const std::string ppm = "P6\n40 30\n255\n" + std::string(im.rgb.begin(), im.rgb.end());
  std::mt19937 rng(11);
  int errors = 0, reads = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string bytes = trial % 2 ? png : ppm;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < flips; ++i) {
      size_t at = rng() % std::min<size_t>(bytes.size(), trial % 3 ? 64 : bytes.size());  // headers more often
      bytes[at] = static_cast<char>(rng());
    }
    if (trial % 5 == 0) bytes.resize(rng() % bytes.size());
    write_bytes(temp_path("mutated"), bytes);
    try {
      const RgbImage r = read_image(temp_path("mutated"));
      EXPECT_EQ(r.rgb.size(), 3 * static_cast<size_t>(r.width) * r.height);
      ++reads;
    } catch (const ImageError&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 30);  // the mutations did reach the checks
  EXPECT_GT(reads, 0);
}

RunOptions parse(std::vector<std::string> args) { return parse_run_options(args); }

std::string usage_error(std::vector<std::string> args) {
  try {
    parse_run_options(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(ShapeIo, CommandLine) {
  RunOptions o = parse({"--image", "f.png", "--algo", "ball", "--overlay", "o.png", "--threshold", "80", "--luma"});
  EXPECT_EQ(o.image, "f.png");
  EXPECT_EQ(o.algo, Algorithm::kBall);
  EXPECT_EQ(o.overlay, "o.png");
  EXPECT_EQ(o.ball.edges.threshold, 80);
  EXPECT_FALSE(o.ball.edges.colour);
  o = parse({"--image", "f.ppm", "--opt", "none,quarter,horizon", "--horizon", "120", "--circle", "320,240,280.5"});
  EXPECT_TRUE(o.gvg.optimise.quarter_resolution);
  EXPECT_TRUE(o.gvg.optimise.horizon_skip);
  EXPECT_FALSE(o.gvg.optimise.circle_skip);
  EXPECT_FALSE(o.gvg.optimise.random_line_skip);
  EXPECT_EQ(o.gvg.horizon_row, 120);
  EXPECT_DOUBLE_EQ(o.gvg.circle_radius, 280.5);
  o = parse({"--image", "f.ppm", "--opt", "-random", "--gradient", "sobel", "--overlapped"});
  EXPECT_TRUE(o.gvg.optimise.quarter_resolution);
  EXPECT_FALSE(o.gvg.optimise.random_line_skip);
  EXPECT_EQ(o.gvg.gradient, GradientOperator::kSobel);
  EXPECT_TRUE(o.gvg.overlapped_grid);
  EXPECT_TRUE(parse({"--help"}).help);
}

TEST(ShapeIo, RenderedInputCarriesItsHorizonAndCircle) {
  RunOptions o = parse({"--render", "-1.2,0,0.57,0,10", "--lens", "fisheye", "--ball", "-0.6,0.3"});
  const RgbImage im = load_input(o);
  EXPECT_EQ(im.width, 640);
  EXPECT_EQ(im.height, 480);
  EXPECT_GT(o.gvg.horizon_row, 0);
  EXPECT_EQ(o.ball.horizon_row, o.gvg.horizon_row);
  EXPECT_NEAR(o.gvg.circle_radius, 240, 0.5);  // the fish-eye's circle inscribed in the height
  o = parse({"--render", "-1.2,0,0.57,0,10", "--horizon", "33"});
  load_input(o);
  EXPECT_EQ(o.gvg.horizon_row, 33);  // given wins
  EXPECT_EQ(o.gvg.circle_radius, 0);
}

TEST(ShapeIo, BadArgumentsNameThemselves) {
  EXPECT_EQ(usage_error({}), "one of --image and --render is required");
  EXPECT_EQ(usage_error({"--image", "f", "--render", "0,0,0.5,0,10"}), "one of --image and --render is required");
  EXPECT_NE(usage_error({"--render", "0,0,0.5,0"}).find("X,Y,Z,YAW,PITCH"), std::string::npos);
  EXPECT_NE(usage_error({"--render", "0,0,-1,0,10"}).find("0 < Z < 10"), std::string::npos);
  EXPECT_NE(usage_error({"--render", "0,0,0.5,0,10", "--lens", "zoom"}).find("--lens 'zoom'"), std::string::npos);
  EXPECT_NE(usage_error({"--render", "0,0,0.5,0,10", "--ball", "1"}).find("--ball '1'"), std::string::npos);
  EXPECT_EQ(usage_error({"--image"}), "--image needs a value");
  EXPECT_NE(usage_error({"--image", "f", "--algo", "canny"}).find("--algo 'canny'"), std::string::npos);
  EXPECT_NE(usage_error({"--image", "f", "--opt", "quater"}).find("--opt 'quater'"), std::string::npos);
  EXPECT_NE(usage_error({"--image", "f", "--threshold", "-3"}).find("--threshold '-3'"), std::string::npos);
  EXPECT_NE(usage_error({"--image", "f", "--threshold", "12x"}).find("whole number"), std::string::npos);
  EXPECT_NE(usage_error({"--image", "f", "--circle", "1,2"}).find("X,Y,R"), std::string::npos);
  EXPECT_NE(usage_error({"--image", "f", "--circle", "1,2,-5"}).find("R > 0"), std::string::npos);
  EXPECT_NE(usage_error({"--image", "f", "--alpha", "nan"}).find("--alpha 'nan'"), std::string::npos);
  EXPECT_NE(usage_error({"--image", "f", "--frobnicate"}).find("unknown option '--frobnicate'"), std::string::npos);
  EXPECT_NE(usage_error({"--image", "f", "stray"}).find("unexpected argument 'stray'"), std::string::npos);
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A white bar on green: one line of two edges.
RgbImage bar_image() {
  RgbImage im;
  im.width = 128, im.height = 96;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      bool white = x >= 60 && x < 68;
      im.rgb.insert(im.rgb.end(), {uint8_t(white ? 240 : 30), uint8_t(white ? 240 : 140), uint8_t(white ? 240 : 40)});
    }
  return im;
}

TEST(ShapeIo, JsonHasEveryTraceAndCandidate) {
  RgbImage im = bar_image();
  GvgOptions o;
  o.optimise = GvgOptimisations{false, false, false, false};
  const GvgResult r = run_gvg(im, luma_of(im), o);
  ASSERT_EQ(r.traces.size(), 2u);  // the bar's two edges
  const std::string json = gvg_json("a \"quoted\" name", im.width, im.height, r);
  EXPECT_EQ(count(json, "\"kind\": \"line\""), 2u);
  EXPECT_EQ(count(json, "\"centre\": [["), 2u);
  EXPECT_NE(json.find("\"image\": \"a \\\"quoted\\\" name\""), std::string::npos);
  EXPECT_NE(json.find("\"grid\": [8, 6]"), std::string::npos);
  EXPECT_EQ(count(json, "{"), count(json, "}"));
  EXPECT_EQ(count(json, "["), count(json, "]"));
  // Both edges' middles are the bar's middle, 63.5.
  for (const EdgeTrace& t : r.traces)
    for (const Point2& c : t.centre) EXPECT_NEAR(c.x, 63.5, 1.0);
  BallResult b;
  b.calls = 17;
  b.candidates.resize(3);
  const std::string bj = ball_json("f", 8, 8, b);
  EXPECT_NE(bj.find("\"calls\": 17"), std::string::npos);
  EXPECT_EQ(count(bj, "\"radius\""), 3u);
}

TEST(ShapeIo, OverlayDrawsOnTheTraces) {
  RgbImage im = bar_image();
  const RgbImage before = im;
  GvgOptions o;
  o.optimise = GvgOptimisations{false, false, false, false};
  const GvgResult r = run_gvg(im, luma_of(im), o);
  draw_traces(im, r);
  const Point2 p = r.traces[0].points[1];
  const uint8_t* px = im.pixel(static_cast<int>(p.x + 0.5), static_cast<int>(p.y + 0.5));
  EXPECT_EQ(px[0], 255);  // a line is drawn red
  EXPECT_EQ(px[1], 0);
  EXPECT_EQ(std::memcmp(im.pixel(10, 10), before.pixel(10, 10), 3), 0);  // away from it nothing changes
}

}  // namespace
