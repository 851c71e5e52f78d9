// host/vision/image_file: camera images from PPM and PNG files, fitted to
// 160x120, as the port's 4:2:2 stream; the LUT file; and tools/vision_run
// on them as a user runs it (build/host/vision_run, or $FUMANOID_HOST_DIR).
#include <gtest/gtest.h>
#include <png.h>


#include <cmath>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "host/vision/frame_regions.hpp"
#include "host/vision/image_file.hpp"
#include "vision_fw/colour_lut.hpp"
#include "support/child_process.hpp"

namespace {

using host::vision::ImageError;
using host::vision::RgbImage;

std::string temp_path(const std::string& name) {
  return std::string(::testing::TempDir()) + "vision_image_file_" + name;
}

// A field with an orange disc of radius r at (cx, cy), scaled by `scale`.
RgbImage disc_scene(int scale, double cx = 100.5, double cy = 60.5, double r = 9) {
  RgbImage im;
  im.width = 160 * scale, im.height = 120 * scale;
  im.rgb.resize(static_cast<size_t>(im.width) * im.height * 3);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      double dx = (x + 0.5) / scale - cx, dy = (y + 0.5) / scale - cy;
      bool ball = dx * dx + dy * dy <= r * r;
      uint8_t* p = &im.rgb[3 * (static_cast<size_t>(y) * im.width + x)];
      p[0] = ball ? 255 : 30, p[1] = ball ? 110 : 140, p[2] = ball ? 0 : 40;
    }
  return im;
}

void write_ppm(const std::string& path, const RgbImage& im, const std::string& header = "") {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  if (header.empty()) std::fprintf(f, "P6\n# a comment\n%d %d\n255\n", im.width, im.height);
  else std::fputs(header.c_str(), f);
  std::fwrite(im.rgb.data(), 1, im.rgb.size(), f);
  std::fclose(f);
}

// Written with libpng's row API, not the library's writer: the reader is
// tested against a file it did not write.
void write_png_rows(const std::string& path, const RgbImage& im) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, im.width, im.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < im.height; ++y)
    png_write_row(png, const_cast<png_bytep>(&im.rgb[static_cast<size_t>(y) * im.width * 3]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

TEST(VisionImageFile, PpmAndPngGiveTheSameStreamAndTheBall) {
  RgbImage scene = disc_scene(1);
  write_ppm(temp_path("disc.ppm"), scene);
  write_png_rows(temp_path("disc.png"), scene);
  RgbImage ppm = host::vision::read_image(temp_path("disc.ppm"));
  RgbImage png = host::vision::read_image(temp_path("disc.png"));
  ASSERT_EQ(ppm.width, 160);
  ASSERT_EQ(ppm.height, 120);
  EXPECT_EQ(ppm.rgb, scene.rgb);
  EXPECT_EQ(png.rgb, scene.rgb);
  std::vector<uint8_t> stream = host::vision::stream_of_image(ppm);
  ASSERT_EQ(stream.size(), 120u * 320u);
  for (uint8_t nibble : stream) ASSERT_LE(nibble, 15);
  // A field pixel pair: BT.601 of (30, 140, 40) = Y 98, Cr 87, Cb 100 -> 6, 5, 6.
  EXPECT_EQ(stream[0], 6);  // Cb
  EXPECT_EQ(stream[1], 6);  // Y0
  EXPECT_EQ(stream[2], 5);  // Cr
  auto regions = host::vision::stream_regions(stream, vision_fw::kDefaultLut, 4);
  int balls = 0;
  for (const auto& r : regions) {
    if (r.object != vision_fw::kOrange) continue;
    ++balls;
    // Pixel centres are at +0.5: the disc's centre at pixel 100, 60.
    EXPECT_NEAR(r.centroid_x, 100, 1);
    EXPECT_NEAR(r.centroid_y, 60, 1);
    EXPECT_NEAR(r.pixels, 3.14159 * 81, 0.1 * 3.14159 * 81);
  }
  EXPECT_EQ(balls, 1);
}

TEST(VisionImageFile, LargerImagesAreScaledDownAndOthersRefused) {
  for (int scale : {2, 4}) {
    RgbImage big = disc_scene(scale);
    RgbImage fitted = host::vision::fit_to_camera(big, "big");
    ASSERT_EQ(fitted.width, 160);
    ASSERT_EQ(fitted.height, 120);
    // Far from the disc the block average is the field's colour.
    EXPECT_EQ(fitted.pixel(5, 5)[1], 140);
    EXPECT_EQ(fitted.pixel(100, 60)[0], 255);
  }
  RgbImage odd;
  odd.width = 100, odd.height = 100, odd.rgb.resize(100 * 100 * 3);
  EXPECT_THROW(host::vision::fit_to_camera(odd, "odd"), ImageError);
}

TEST(VisionImageFile, BadFilesSayWhatIsWrong) {
  RgbImage scene = disc_scene(1);
  auto message = [](const std::string& path) {
    try {
      host::vision::read_image(path);
    } catch (const ImageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(temp_path("missing.ppm")).find("cannot open"), std::string::npos);
  write_bytes(temp_path("text.txt"), "hello, world\n");
  EXPECT_NE(message(temp_path("text.txt")).find("neither"), std::string::npos);
  write_ppm(temp_path("deep.ppm"), scene, "P6 160 120 65535\n");
  EXPECT_NE(message(temp_path("deep.ppm")).find("maxval"), std::string::npos);
  write_bytes(temp_path("short.ppm"), "P6 160 120 255\nabc");
  EXPECT_NE(message(temp_path("short.ppm")).find("truncated"), std::string::npos);
  write_bytes(temp_path("noheader.ppm"), "P6 x");
  EXPECT_NE(message(temp_path("noheader.ppm")).find("width"), std::string::npos);
  write_bytes(temp_path("broken.png"), std::string("\x89PNG\r\n\x1a\n", 8) + "not a png at all");
  EXPECT_NE(message(temp_path("broken.png")).find("PNG"), std::string::npos);
}

TEST(VisionImageFile, LutFilesAreExactly4096Bytes) {
  vision_fw::Lut lut;
  for (int i = 0; i < 4096; ++i) lut.entry[i] = static_cast<uint8_t>(i * 7);
  host::vision::write_lut(temp_path("lut.bin"), lut);
  vision_fw::Lut back = host::vision::read_lut(temp_path("lut.bin"));
  EXPECT_EQ(0, std::memcmp(back.entry, lut.entry, 4096));
  write_bytes(temp_path("short.lut"), std::string(4095, '\1'));
  write_bytes(temp_path("long.lut"), std::string(4097, '\1'));
  EXPECT_THROW(host::vision::read_lut(temp_path("short.lut")), ImageError);
  EXPECT_THROW(host::vision::read_lut(temp_path("long.lut")), ImageError);
}

// tools/vision_run in a process: its exit status and stdout.
using child::ToolRun;
ToolRun vision_run(const std::string& args) { return child::run_tool("vision_run", args); }

std::string regions_part(const std::string& json) {
  size_t at = json.find("\"regions\": [");
  return at == std::string::npos ? "" : json.substr(at);
}

TEST(VisionRunTool, BadArgumentsExitWith2AndBadFilesWith1) {
  for (const char* args : {"--algo hough", "--backend fpga", "--threshold 16", "--threshold x", "--edge-threshold 0",
                           "--backend simavr --algo edges --min-pixels 300", "--backend simavr --min-pixels 2", "--image", "--bogus 1"}) {
    ToolRun r = vision_run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.out, "") << args << ": nothing on stdout";
  }
  EXPECT_EQ(vision_run("--image /nonexistent/x.ppm").status, 1);
  write_bytes(temp_path("tool_short.lut"), "abc");
  EXPECT_EQ(vision_run("--lut " + temp_path("tool_short.lut")).status, 1);
}

TEST(VisionRunTool, ImageLutAndBothBackendsAgree) {
  RgbImage scene = disc_scene(4, 40.5, 90.5, 7);  // a 640x480 file
  write_png_rows(temp_path("tool.png"), scene);
  host::vision::write_lut(temp_path("tool.lut"), vision_fw::kDefaultLut);
  ToolRun host_run = vision_run("--image " + temp_path("tool.png") + " --lut " + temp_path("tool.lut"));
  ASSERT_EQ(host_run.status, 0) << "is build/host/vision_run built? (make tools)";
  EXPECT_NE(host_run.out.find("\"backend\": \"host\""), std::string::npos);
  EXPECT_NE(host_run.out.find("{\"object\": 1, "), std::string::npos) << host_run.out;
  EXPECT_NE(host_run.out.find("\"centroid\": [40, 90]"), std::string::npos) << host_run.out;
  ToolRun sim = vision_run("--image " + temp_path("tool.png") + " --backend simavr");
  ASSERT_EQ(sim.status, 0);
  EXPECT_NE(sim.out.find("\"cycles\": "), std::string::npos);
  EXPECT_NE(sim.out.find("\"late_lines\": 0"), std::string::npos);
  // The real image on the camera pins gives what the host build gives (one
  // region a line, in the same order: the same algorithm on the same classes).
  EXPECT_EQ(regions_part(sim.out), regions_part(host_run.out));
  ToolRun grid = vision_run("--image " + temp_path("tool.png") + " --algo grid --threshold 3");
  ASSERT_EQ(grid.status, 0);
  std::vector<std::vector<int>> rows;
  for (size_t at = grid.out.find("\n  ["); at != std::string::npos; at = grid.out.find("\n  [", at + 1)) {
    std::vector<int> row;
    const char* p = grid.out.c_str() + at + 4;
    while (*p && *p != ']') {
      row.push_back(static_cast<int>(std::strtol(p, const_cast<char**>(&p), 10)));
      while (*p == ',' || *p == ' ') ++p;
    }
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 24u);
  for (const auto& row : rows) ASSERT_EQ(row.size(), 32u);
  // The cell of the ball's centre (40 / 5, 90 / 5): orange on orange; a
  // corner: field on field (table 10.2: a lone object is both).
  EXPECT_EQ(rows[18][8], 0x11);
  EXPECT_EQ(rows[0][0], 0x44);
  // The module's grid over the bus in simavr: the same 24 rows.
  ToolRun sim_grid = vision_run("--image " + temp_path("tool.png") + " --algo grid --threshold 3 --backend simavr");
  ASSERT_EQ(sim_grid.status, 0);
  EXPECT_NE(sim_grid.out.find("\"frame_cycles\": ["), std::string::npos);
  EXPECT_NE(sim_grid.out.find("\"late_lines\": 0"), std::string::npos);
  EXPECT_EQ(sim_grid.out.substr(sim_grid.out.find("\"grid\": [")), grid.out.substr(grid.out.find("\"grid\": [")));
  // Edges: the ball's outline, segments within its box (33..47, 83..97).
  ToolRun edges = vision_run("--image " + temp_path("tool.png") + " --algo edges");
  ASSERT_EQ(edges.status, 0);
  EXPECT_NE(edges.out.find("\"segments\": [\n  {\"from\": [3"), std::string::npos) << edges.out;
  EXPECT_EQ(edges.out.find("\"from\": [1"), std::string::npos) << "no segment outside the ball: " << edges.out;
  // The edges image over the bus in simavr: the same segments, in the same order.
  // (The edges take the raw nibbles: a --lut changes nothing.)
  ToolRun sim_edges = vision_run("--image " + temp_path("tool.png") + " --lut " + temp_path("tool.lut") + " --algo edges --backend simavr");
  ASSERT_EQ(sim_edges.status, 0);
  EXPECT_NE(sim_edges.out.find("\"camera_frames\": "), std::string::npos);
  EXPECT_EQ(sim_edges.out.substr(sim_edges.out.find("\"segments\": [")), edges.out.substr(edges.out.find("\"segments\": [")));
}

}  // namespace
