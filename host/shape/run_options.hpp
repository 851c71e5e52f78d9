// shape_run's command line (tools/shape_run.cpp), parsed apart from main()
// so that tests can feed it bad arguments. Every error names the argument
// and what was expected.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>
#include "host/shape/ball_search.hpp"
#include "host/shape/gvg_options.hpp"

namespace host {
namespace shape {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Algorithm { kGvg, kBall };

struct RunOptions {
  std::string image, overlay;
  Algorithm algo = Algorithm::kGvg;
  GvgOptions gvg;
  BallOptions ball;
  bool help = false;
};

extern const char* const kShapeRunUsage;

// argv[1..argc-1]; throws UsageError.
RunOptions parse_run_options(const std::vector<std::string>& args);

}  // namespace shape
}  // namespace host
