// shape_run's command line (tools/shape_run.cpp), parsed apart from main()
// so that tests can feed it bad arguments. Every error names the argument
// and what was expected.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>
#include "host/shape/ball_search.hpp"
#include "host/shape/gvg_options.hpp"
#include "host/shape/image.hpp"

namespace host {
namespace shape {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Algorithm { kGvg, kBall };

// A simulated view instead of a file: the camera's pose (m, degrees), the
// lens, the ball on the carpet (host/shape/field_view, host/world/camera).
struct RenderRequest {
  bool on = false;
  double x = -1.2, y = 0, z = 0.57, yaw_deg = 0, pitch_deg = 10;
  bool fisheye = false;
  double ball_x = -0.6, ball_y = 0.3;
};

struct RunOptions {
  std::string image, overlay;
  RenderRequest render;
  Algorithm algo = Algorithm::kGvg;
  GvgOptions gvg;
  BallOptions ball;
  bool help = false;
};

extern const char* const kShapeRunUsage;

// argv[1..argc-1]; throws UsageError.
RunOptions parse_run_options(const std::vector<std::string>& args);

// The frame to work on: the --image file, or the --render view, whose
// horizon and image circle then go into the options unless given.
RgbImage load_input(RunOptions& options);

}  // namespace shape
}  // namespace host
