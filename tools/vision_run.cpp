// vision_run: vision_fw's algorithms on a camera image, the results as JSON
// (issue 4 part 5). The image is a file (--image, PPM or PNG, 160x120 or
// 320x240/640x480 scaled down) or a view rendered by the simulated camera
// (host/world/camera.hpp); either becomes the 4:2:2 nibble stream the
// module's port sees, and the firmware runs on it:
//   --backend host    the firmware's code compiled for the PC, its camera
//                     interface fed from the stream (vision_fw/host/camera.cpp)
//   --backend simavr  the real image (build/avr/vision_fw.elf) in simavr with
//                     the stream on its pins (host/simavr/camera_part.hpp);
//                     regions (read from its RAM) or the grid (read over the
//                     bus: algorithm 1, both halves), with the image's
//                     built-in LUT, and the frames' cycles; edges: the edges
//                     image (build/avr/vision_fw_edges.elf), its segments
//                     read over the bus, the frame of segments' cycles and
//                     the camera frames it took (the edges take the raw
//                     nibbles: --lut is read and changes nothing, on either
//                     backend)
//
//   build/host/vision_run [--image F.ppm|F.png] [--lut F] [--algo regions|grid|edges]
//       [--backend host|simavr] [--min-pixels N] [--threshold N (grid)] [--edge-threshold N]
//       [--camera x,y,z,yaw_deg,pitch_deg] [--ball x,y] [--lens pinhole|fisheye]
//       [--seed N] [--noise sigma] [--ppm view.ppm]
//
// Rendered by default: the 2009 robot's camera height, 1 m behind the centre
// spot, facing the yellow goal 20 deg down; the ball 1 m ahead of it. --lut
// is a 4096-byte file (tools/lut_tool writes one); without it the
// firmware's built-in kDefaultLut. --ppm writes the stream as the port sees
// it (nibbles back to 8 bits, BT.601 to RGB). Bad arguments: a message on
// stderr and exit status 2; an unreadable file: exit status 1.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include "host/vision/frame_regions.hpp"
#include "host/vision/image_file.hpp"
#include "host/vision/simavr_frames.hpp"
#include "host/world/camera.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/grid.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Options {
  std::string image, lut, algo = "regions", backend = "host", ppm;
  double cam[5] = {-1.0, 0.0, 0.57, 0.0, 20.0}, ball[2] = {0.0, 0.0};
  bool fisheye = false;
  host::world::CameraNoise noise;
  unsigned min_pixels = 4, threshold = 3, edge_threshold = 6;
};

struct Usage {
  std::string error;
};

int usage(const std::string& error = "") {
  if (!error.empty()) std::fprintf(stderr, "vision_run: %s\n", error.c_str());
  std::fprintf(stderr,
               "usage: vision_run [--image F.ppm|F.png] [--lut F] [--algo regions|grid|edges] [--backend host|simavr]\n"
               "                  [--min-pixels N] [--threshold N] [--edge-threshold N] [--camera x,y,z,yaw_deg,pitch_deg]\n"
               "                  [--ball x,y]"
               " [--lens pinhole|fisheye] [--seed N] [--noise sigma] [--ppm view.ppm]\n");
  return 2;
}

unsigned whole_number(const std::string& option, const char* value, unsigned lo, unsigned hi) {
  char* end = nullptr;
  unsigned long n = std::strtoul(value, &end, 10);
  if (end == value || *end != '\0' || value[0] == '-' || n < lo || n > hi)
    throw Usage{option + " '" + value + "': a whole number " + std::to_string(lo) + "-" + std::to_string(hi)};
  return static_cast<unsigned>(n);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") throw Usage{};
    const char* value = i + 1 < argc ? argv[++i] : nullptr;
    if (!value) throw Usage{a + " needs a value"};
    const std::string v = value;
    int used = 0;
    if (a == "--image") o.image = v;
    else if (a == "--lut") o.lut = v;
    else if (a == "--ppm") o.ppm = v;
    else if (a == "--algo") {
      if (v != "regions" && v != "grid" && v != "edges") throw Usage{"--algo '" + v + "': regions, grid or edges"};
      o.algo = v;
    } else if (a == "--backend") {
      if (v != "host" && v != "simavr") throw Usage{"--backend '" + v + "': host or simavr"};
      o.backend = v;
    } else if (a == "--min-pixels") o.min_pixels = whole_number(a, value, 0, 19200);
    else if (a == "--threshold") o.threshold = whole_number(a, value, 1, vision_fw::kMaxGridThreshold);
    else if (a == "--edge-threshold") o.edge_threshold = whole_number(a, value, 1, 90);
    else if (a == "--camera") {
      if (std::sscanf(value, "%lf,%lf,%lf,%lf,%lf%n", &o.cam[0], &o.cam[1], &o.cam[2], &o.cam[3], &o.cam[4], &used) != 5 ||
          value[used] != '\0')
        throw Usage{"--camera '" + v + "': expected x,y,z,yaw_deg,pitch_deg (m, degrees)"};
    } else if (a == "--ball") {
      if (std::sscanf(value, "%lf,%lf%n", &o.ball[0], &o.ball[1], &used) != 2 || value[used] != '\0')
        throw Usage{"--ball '" + v + "': expected x,y (m)"};
    } else if (a == "--lens") {
      if (v != "pinhole" && v != "fisheye") throw Usage{"--lens '" + v + "': pinhole or fisheye"};
      o.fisheye = v == "fisheye";
    } else if (a == "--seed") o.noise.seed = whole_number(a, value, 0, 0xFFFFFFFFu);
    else if (a == "--noise") {
      char* end = nullptr;
      double sigma = std::strtod(value, &end);
      if (end == value || *end != '\0' || !(sigma >= 0 && sigma <= 100))
        throw Usage{"--noise '" + v + "': a standard deviation 0-100"};
      o.noise.y_sigma = o.noise.chroma_sigma = sigma;
    } else throw Usage{"unknown option '" + a + "'"};
  }
  if (o.backend == "simavr" && o.algo == "edges" && o.min_pixels > 255)
    throw Usage{"--backend simavr --algo edges: --min-pixels is the module's register, 0-255"};
  if (o.backend == "simavr" && o.algo != "edges" && o.min_pixels != 4)
    throw Usage{"--backend simavr: the firmware keeps regions of 4 pixels or more (--min-pixels 4)"};
  if (o.backend == "simavr" && o.algo != "edges" && !o.lut.empty())
    throw Usage{"--backend simavr uses the image's built-in LUT (no bootloader to upload --lut yet)"};
  return o;
}

// The port's stream: the image file's, or a rendered view's.
std::vector<uint8_t> input_stream(const Options& o, double& render_ms) {
  if (!o.image.empty())
    return host::vision::stream_of_image(host::vision::fit_to_camera(host::vision::read_image(o.image), o.image));
  host::world::CameraScene scene;
  scene.ball[0] = o.ball[0], scene.ball[1] = o.ball[1], scene.ball[2] = scene.geometry.ball_diameter / 2;
  host::world::CameraPose pose = host::world::camera_looking(o.cam[0], o.cam[1], o.cam[2], o.cam[3] * kDeg, o.cam[4] * kDeg);
  auto start = std::chrono::steady_clock::now();
  host::world::CameraFrame frame = host::world::render(
      o.fisheye ? host::world::fisheye_camera() : host::world::pinhole_camera(), pose, scene, o.noise);
  render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return frame.stream;
}

uint8_t clamp_byte(double v) { return static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v + 0.5); }

void write_ppm(const std::string& path, const std::vector<uint8_t>& stream) {
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) throw host::vision::ImageError(path + ": cannot write");
  std::fprintf(out, "P6\n160 120\n255\n");
  for (size_t pair = 0; pair < stream.size() / 4; ++pair)
    for (int i = 0; i < 2; ++i) {
      const uint8_t* p = &stream[4 * pair];
      // The nibble's cell centre, BT.601 studio range back to RGB.
      double y = p[1 + 2 * i] * 16 + 8, cr = p[2] * 16 + 8, cb = p[0] * 16 + 8, yy = 1.164 * (y - 16);
      uint8_t rgb[3] = {clamp_byte(yy + 1.596 * (cr - 128)), clamp_byte(yy - 0.813 * (cr - 128) - 0.391 * (cb - 128)),
                        clamp_byte(yy + 2.018 * (cb - 128))};
      std::fwrite(rgb, 1, 3, out);
    }
  if (std::fclose(out) != 0) throw host::vision::ImageError(path + ": cannot write");
}

void print_regions(const std::vector<vision_fw::RegionResult>& regions) {
  std::printf(", \"regions\": [");
  for (size_t i = 0; i < regions.size(); ++i) {
    const vision_fw::RegionResult& r = regions[i];
    std::printf("%s\n  {\"object\": %u, \"pixels\": %u, \"centroid\": [%u, %u], \"bbox\": [%u, %u, %u, %u]}",
                i ? "," : "", r.object, r.pixels, r.centroid_x, r.centroid_y, r.x_min, r.y_min, r.x_max, r.y_max);
  }
  std::printf("\n]");
}

void print_segments(const std::vector<vision_fw::EdgeResult>& segments) {
  std::printf(", \"direction_unit_deg\": 22.5, \"segments\": [");
  for (size_t i = 0; i < segments.size(); ++i) {
    const vision_fw::EdgeResult& s = segments[i];
    std::printf("%s\n  {\"from\": [%u, %u], \"to\": [%u, %u], \"direction\": %u, \"pixels\": %u}", i ? "," : "", s.x0,
                s.y0, s.x1, s.y1, s.direction, s.pixels);
  }
  std::printf("\n]");
}

void print_grid(const std::vector<uint8_t>& cells) {
  std::printf(", \"grid_cell\": \"foreground << 4 | background\", \"grid\": [");
  for (int r = 0; r < vision_fw::kGridRows; ++r) {
    std::printf("%s\n  [", r ? "," : "");
    for (int c = 0; c < vision_fw::kGridColumns; ++c)
      std::printf("%s%u", c ? ", " : "", cells[static_cast<size_t>(r) * vision_fw::kGridColumns + c]);
    std::printf("]");
  }
  std::printf("\n]");
}

int run(const Options& o) {
  double render_ms = 0;
  std::vector<uint8_t> stream = input_stream(o, render_ms);
  if (!o.ppm.empty()) write_ppm(o.ppm, stream);
  vision_fw::Lut lut = o.lut.empty() ? vision_fw::kDefaultLut : host::vision::read_lut(o.lut);
  // Everything is computed before the first byte goes out: an error leaves
  // no half a JSON object on stdout.
  std::vector<vision_fw::RegionResult> regions;
  std::vector<uint8_t> grid;
  std::vector<vision_fw::EdgeResult> segments;
  host::vision::SimavrVisionRun sim;
  host::vision::SimavrGridRun sim_grid;
  host::vision::SimavrEdgesRun sim_edges;
  if (o.backend == "simavr") {
    // libsimavr's loader prints on stdout: sent to stderr, the JSON stays clean.
    std::fflush(stdout);
    int saved_stdout = dup(1);
    dup2(2, 1);
    try {
      if (o.algo == "grid") sim_grid = host::vision::run_grid_simavr_bus(stream, static_cast<uint8_t>(o.threshold));
      else if (o.algo == "edges")
        sim_edges = host::vision::run_edges_simavr_bus(stream, static_cast<uint8_t>(o.edge_threshold),
                                                       static_cast<uint8_t>(o.min_pixels));
      else sim = host::vision::run_vision_simavr(host::vision::vision_fw_elf(), stream, 2);
    } catch (...) {
      std::fflush(stdout);
      dup2(saved_stdout, 1);
      close(saved_stdout);
      throw;
    }
    std::fflush(stdout);
    dup2(saved_stdout, 1);
    close(saved_stdout);
    if (o.algo == "grid") grid = sim_grid.cells;
    else if (o.algo == "edges") segments = sim_edges.segments;
    else regions = sim.frames.back().results;
  } else if (o.algo == "grid") {
    grid = host::vision::stream_grid(stream, lut, static_cast<uint8_t>(o.threshold));
  } else if (o.algo == "edges") {
    segments = host::vision::stream_edges(
        stream, vision_fw::EdgeSettings{static_cast<uint8_t>(o.edge_threshold), static_cast<uint8_t>(std::min(o.min_pixels, 255u))});
  } else {
    regions = host::vision::stream_regions(stream, lut, static_cast<uint16_t>(o.min_pixels));
  }
  std::printf("{\"backend\": \"%s\", \"algo\": \"%s\", \"render_ms\": %.3f", o.backend.c_str(), o.algo.c_str(), render_ms);
  if (o.backend == "simavr" && o.algo == "grid") {
    // The grid over the bus: two camera frames, rows 0-11 and 12-23.
    std::printf(", \"cycles\": %llu, \"frame_cycles\": [%llu, %llu], \"longest_line_cycles\": %llu, \"late_lines\": %u",
                static_cast<unsigned long long>(sim_grid.top_cycles + sim_grid.bottom_cycles),
                static_cast<unsigned long long>(sim_grid.top_cycles), static_cast<unsigned long long>(sim_grid.bottom_cycles),
                static_cast<unsigned long long>(sim_grid.worst_line_cycles), sim_grid.late_lines);
  } else if (o.backend == "simavr" && o.algo == "edges") {
    // A frame of segments over the bus: a band of lines a camera frame.
    std::printf(", \"cycles\": %llu, \"camera_frames\": %llu, \"longest_line_cycles\": %llu, \"late_lines\": %u",
                static_cast<unsigned long long>(sim_edges.busy_cycles), static_cast<unsigned long long>(sim_edges.camera_frames),
                static_cast<unsigned long long>(sim_edges.worst_line_cycles), sim_edges.late_lines);
  } else if (o.backend == "simavr") {
    const host::vision::SimavrRegionFrame& f = sim.frames.back();
    std::printf(", \"cycles\": %llu, \"longest_line_cycles\": %llu, \"late_lines\": %u",
                static_cast<unsigned long long>(f.busy_cycles), static_cast<unsigned long long>(f.worst_line_cycles),
                sim.late_lines);
  }
  if (o.algo == "grid") print_grid(grid);
  else if (o.algo == "edges") print_segments(segments);
  else print_regions(regions);
  std::printf("}\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const Usage& u) {
    return usage(u.error);
  }
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_run: %s\n", e.what());
    return 1;
  }
}
