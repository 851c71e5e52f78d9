// bench_shape: the shape-based vision's figures for `make bench` (host/shape,
// thesis chapter 11), one thread, -O3, against OpenCV on the same frames:
//
//   shape.gvg_vs_canny_speedup   cv::Canny's time over GVG's (gradients, ERs,
//                                graph, traces and their colour), summed over
//                                the HULKs frames and two rendered views, both
//                                from the same luma plane (table 11.2: ~10x);
//                                _unoptimised_ the same without table 11.1's skips
//   shape.gvg_<row>_us           table 11.1's rows on its test view (the robot
//                                on a penalty mark facing the far goal, the
//                                fish-eye), each adding one optimisation
//   shape.opt_<name>_speedup     each row's speed-up over the row before
//   shape.ball_calls_512         algorithm 2's calls per 512x512 frame (fig.
//                                11.14: 435-1338), mean over the six HULKs
//                                frames cut to 512 wide and padded to 512 high
//   shape.ball_calls_512_rendered  the same over six rendered balls
//   shape.ball_ms                the ball detector on a VGA frame, all stages
//
// Prints `RESULT <name> <value> <unit> <limit|null>` lines; other lines are notes.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "host/shape/ball_search.hpp"
#include "host/shape/field_view.hpp"
#include "host/shape/gvg.hpp"

namespace {

using namespace host::shape;
namespace world = host::world;
using Clock = std::chrono::steady_clock;
constexpr double kDeg = 3.14159265358979323846 / 180;

void result(const char* name, double value, const char* unit, double limit = NAN) {
  if (std::isnan(limit)) std::printf("RESULT %s %.6g %s null\n", name, value, unit);
  else std::printf("RESULT %s %.6g %s %.6g\n", name, value, unit, limit);
}

// The median time of one call, in microseconds, over `repeats` calls.
template <class F>
double median_us(int repeats, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    auto start = Clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

struct Frame {
  std::string name;
  RgbImage image;
  GreyImage luma;
  GvgOptions options;  // horizon and circle of this frame
};

// Table 11.1's test: on a penalty mark (1.8 m before the blue goal), facing
// the yellow goal across the field, the 2009 head's 0.57 m, 10 deg down;
// the fish-eye's 180-degree image circle inscribed in the frame's height.
Frame rendered(const char* name, const world::CameraIntrinsics& k, bool fisheye) {
  world::CameraScene scene;
  scene.ball[0] = -0.6, scene.ball[1] = 0.3;
  const world::CameraPose pose = world::camera_looking(-1.2, 0.0, 0.57, 0.0, 10 * kDeg);
  Frame f{name, render_view(k, pose, scene), {}, {}};
  f.luma = luma_of(f.image);
  f.options.horizon_row = horizon_row(k, pose);
  if (fisheye) f.options.circle_x = k.cx(), f.options.circle_y = k.cy(), f.options.circle_radius = k.focal_px() * 1.5707963;
  return f;
}

// HULKs' horizon from their label file, the top-most of its two ends.
int hulks_horizon(const std::string& json_path) {
  std::ifstream in(json_path);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  double top = 1e9;
  for (std::string key : {"\"left_horizon_y\":", "\"right_horizon_y\":"}) {
    size_t at = s.find(key);
    if (at != std::string::npos) top = std::min(top, std::strtod(s.c_str() + at + key.size(), nullptr));
  }
  return top < 1e9 ? std::max(0, static_cast<int>(top)) : -1;
}

std::vector<Frame> frames() {
  // The five labelled frames and the one with the ball (no label file: no horizon).
  std::vector<Frame> out;
  const char* env = std::getenv("FUMANOID_DATA_DIR");
  const std::string dir = std::string(env && *env ? env : "../shared/data") + "/field-images/";
  for (const char* id : {"1687078170", "1687078220", "1687084058", "1687086244", "1687088675"}) {
    const std::string base = dir + "hulks_field_" + id;
    try {
      Frame f{std::string("hulks_") + id, read_image(base + ".ppm"), {}, {}};
      f.luma = luma_of(f.image);
      f.options.horizon_row = hulks_horizon(base + ".json");
      out.push_back(std::move(f));
    } catch (const ImageError& e) {
      std::printf("note: %s (the HULKs frames are left out)\n", e.what());
      break;
    }
  }
  try {
    Frame f{"hulks_ball", read_image(dir + "hulks_rome_bottom_ball.ppm"), {}, {}};
    f.luma = luma_of(f.image);
    out.push_back(std::move(f));
  } catch (const ImageError&) {
  }
  out.push_back(rendered("rendered_pinhole", vga_pinhole(), false));
  out.push_back(rendered("rendered_fisheye", vga_fisheye(), true));
  return out;
}

void gvg_against_canny(const std::vector<Frame>& all) {
  double gvg_total = 0, canny_total = 0, plain_total = 0;
  for (const Frame& f : all) {
    cv::Mat grey(f.luma.height, f.luma.width, CV_8UC1, const_cast<uint8_t*>(f.luma.value.data())), edges;
    size_t traces = 0;
    const double gvg = median_us(300, [&] { traces = run_gvg(f.image, f.luma, f.options).traces.size(); });
    GvgOptions plain = f.options;
    plain.optimise = GvgOptimisations{false, false, false, false};
    plain_total += median_us(100, [&] { run_gvg(f.image, f.luma, plain); });
    const double canny = median_us(60, [&] { cv::Canny(grey, edges, 50, 150, 3, false); });
    std::printf("  %-18s GVG %7.1f us (%3zu traces)   Canny %7.1f us (%d edge pixels)   %5.1fx\n", f.name.c_str(), gvg,
                traces, canny, cv::countNonZero(edges), canny / gvg);
    gvg_total += gvg, canny_total += canny;
  }
  result("shape.gvg_vs_canny_speedup", canny_total / gvg_total, "x", 10);
  result("shape.gvg_unoptimised_vs_canny_speedup", canny_total / plain_total, "x");
  result("shape.gvg_us_per_frame", gvg_total / all.size(), "us");
  result("shape.canny_us_per_frame", canny_total / all.size(), "us");
}

void table_11_1(const Frame& f) {
  struct Row {
    const char* name;
    const char* speedup;
    GvgOptimisations optimise;
  };
  const Row rows[] = {
      {"shape.gvg_none_us", nullptr, {false, false, false, false}},
      {"shape.gvg_quarter_us", "shape.opt_quarter_speedup", {true, false, false, false}},
      {"shape.gvg_horizon_us", "shape.opt_horizon_speedup", {true, true, false, false}},
      {"shape.gvg_circle_us", "shape.opt_circle_speedup", {true, true, true, false}},
      {"shape.gvg_random_us", "shape.opt_random_speedup", {true, true, true, true}},
  };
  double first = 0, last = 0;
  for (const Row& row : rows) {
    GvgOptions o = f.options;
    o.optimise = row.optimise;
    const double us = median_us(300, [&] { run_gvg(f.image, f.luma, o); });
    result(row.name, us, "us");
    if (row.speedup) result(row.speedup, last / us, "x");
    if (!row.speedup) first = us;
    last = us;
  }
  result("shape.gvg_all_optimisations_speedup", first / last, "x");
}

void ball_calls() {
  // Six balls on a 512x512 pinhole view, as fig. 11.14's six frames.
  world::CameraIntrinsics k = vga_pinhole();
  k.width = k.height = 512;
  const world::CameraPose pose = world::camera_looking(0.5, -0.4, 0.57, 15 * kDeg, 28 * kDeg);
  const double balls[6][2] = {{1.1, -0.5}, {1.3, -0.1}, {1.0, -0.3}, {1.5, -0.6}, {0.95, -0.15}, {1.2, 0.1}};
  int total = 0, lo = 1 << 30, hi = 0, found = 0;
  for (const auto& b : balls) {
    world::CameraScene scene;
    scene.ball[0] = b[0], scene.ball[1] = b[1];
    const RgbImage image = render_view(k, pose, scene);
    const BallResult r = detect_balls(image, BallOptions{});
    Point2 truth;
    double radius;
    ball_in_image(k, pose, scene, truth, radius);
    for (const BallCandidate& c : r.candidates) found += std::hypot(c.centre_x - truth.x, c.centre_y - truth.y) < 3;
    total += r.calls, lo = std::min(lo, r.calls), hi = std::max(hi, r.calls);
  }
  std::printf("  512x512 rendered: calls %d..%d, %d of 6 balls found\n", lo, hi, found);
  result("shape.ball_calls_512_rendered", total / 6.0, "calls");
  result("shape.ball_found_512_rendered", found, "of_6");
}

// The real frames as fig. 11.14's 512x512: the middle 512 columns, 32
// black rows below (no edges there). Luma edges: the SPL ball is black and white.
void ball_calls_real(const std::vector<Frame>& all) {
  BallOptions o;
  o.edges.colour = false;
  int total = 0, n = 0, lo = 1 << 30, hi = 0;
  for (const Frame& f : all) {
    if (f.name.rfind("hulks", 0) != 0 || f.image.width != 640 || f.image.height != 480) continue;
    RgbImage square;
    square.width = square.height = 512;
    square.rgb.assign(3 * 512 * 512, 0);
    for (int y = 0; y < 480; ++y) std::copy_n(f.image.pixel(64, y), 3 * 512, square.pixel(0, y));
    const BallResult r = detect_balls(square, o);
    total += r.calls, ++n, lo = std::min(lo, r.calls), hi = std::max(hi, r.calls);
  }
  if (n == 0) return std::puts("note: no HULKs frames, no shape.ball_calls_512"), void();
  std::printf("  512x512 HULKs frames: calls %d..%d over %d frames\n", lo, hi, n);
  result("shape.ball_calls_512", static_cast<double>(total) / n, "calls", 1338);
}

void ball_time(const Frame& f) {
  BallOptions o;
  o.horizon_row = f.options.horizon_row;
  result("shape.ball_ms", median_us(20, [&] { detect_balls(f.image, o); }) / 1000, "ms");
}

}  // namespace

int main() {
  cv::setNumThreads(1);  // one thread, as GVG
  const std::vector<Frame> all = frames();
  gvg_against_canny(all);
  table_11_1(all.back());
  ball_calls();
  ball_calls_real(all);
  ball_time(all.back());
  return 0;
}
