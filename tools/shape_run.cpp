// shape_run: the shape-based vision of thesis chapter 11 on one image file
// (binary PPM or PNG): GVG's edge traces (11.1) or the ball candidates of
// the edge-orientation histogram search (11.2), as JSON on stdout, and the
// results drawn on the image with --overlay. docs/shape_vision.md.
//
//   build/host/shape_run --image F.ppm|F.png [--algo gvg|ball] [--opt LIST] [--overlay out.png]
//   build/host/shape_run --render X,Y,Z,YAW,PITCH [--lens fisheye] [--ball X,Y] ...  (the simulated field)
#include <cstdio>
#include <string>
#include <vector>

#include "host/shape/overlay.hpp"
#include "host/shape/report_json.hpp"
#include "host/shape/run_options.hpp"

int main(int argc, char** argv) {
  using namespace host::shape;
  try {
    RunOptions o = parse_run_options(std::vector<std::string>(argv + 1, argv + argc));
    if (o.help) return std::fputs(kShapeRunUsage, stdout), 0;
    RgbImage image = load_input(o);
    const GreyImage luma = luma_of(image);
    std::string json;
    if (o.algo == Algorithm::kGvg) {
      const GvgResult result = run_gvg(image, luma, o.gvg);
      json = gvg_json(o.image, image.width, image.height, result);
      draw_traces(image, result);
    } else {
      const BallResult result = detect_balls(image, o.ball);
      json = ball_json(o.image, image.width, image.height, result);
      draw_balls(image, result);
    }
    if (!o.overlay.empty()) write_png(o.overlay, image);
    std::fputs(json.c_str(), stdout);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "shape_run: %s\n%s", e.what(), kShapeRunUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shape_run: %s\n", e.what());
    return 1;
  }
}
