#include "host/shape/run_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "host/shape/field_view.hpp"

namespace host {
namespace shape {

const char* const kShapeRunUsage =
    "usage: shape_run --image F.ppm|F.png [--algo gvg|ball] [--opt LIST] [--overlay out.png]\n"
    "       shape_run --render X,Y,Z,YAW,PITCH [--lens pinhole|fisheye] [--ball X,Y] ...   the simulated field\n"
    "                 (camera in m and degrees, pitch down; VGA; horizon and fish-eye circle from the pose)\n"
    "  GVG (thesis 11.1):\n"
    "    --opt LIST          table 11.1's optimisations, comma-separated: all (default), none,\n"
    "                        quarter, horizon, circle, random to switch one on, -NAME to switch it off\n"
    "    --horizon ROW       the horizon's top-most row (over-horizon skip)\n"
    "    --circle X,Y,R      the fish-eye's image circle (out-of-circle skip)\n"
    "    --gradient roberts|sobel   --overlapped   --threshold N   --seed N\n"
    "  ball (thesis 11.2):\n"
    "    --threshold N       edge magnitude after non-maxima suppression\n"
    "    --horizon ROW       no candidate wholly above it (a ball lies on the carpet)\n"
    "    --luma              edges of the luma only (a black and white ball), not the strongest colour channel\n"
    "    --max-zeros N  --depth N  --min-window N  --alpha A  --beta B  --min-radial R  --no-outlier-tests\n";

namespace {

long whole_number(const std::string& option, const std::string& value, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  long n = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || errno != 0 || n < lo || n > hi)
    throw UsageError(option + " '" + value + "': expected a whole number " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  return n;
}

double real_number(const std::string& option, const std::string& value, double lo, double hi) {
  char* end = nullptr;
  double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << option << " '" << value << "': expected a number " << lo << ".." << hi;
    throw UsageError(s.str());
  }
  return v;
}

void set_optimisations(const std::string& list, GvgOptimisations& o) {
  std::stringstream items(list);
  std::string item;
  bool any = false;
  while (std::getline(items, item, ',')) {
    any = true;
    const bool on = item.empty() || item[0] != '-';
    const std::string name = on ? item : item.substr(1);
    if (name == "all" && on) o = GvgOptimisations{};
    else if (name == "none" && on) o = GvgOptimisations{false, false, false, false};
    else if (name == "quarter") o.quarter_resolution = on;
    else if (name == "horizon") o.horizon_skip = on;
    else if (name == "circle") o.circle_skip = on;
    else if (name == "random") o.random_line_skip = on;
    else
      throw UsageError("--opt '" + item + "': expected all, none, quarter, horizon, circle or random (or -NAME)");
  }
  if (!any) throw UsageError("--opt '': expected a comma-separated list");
}

}  // namespace

RunOptions parse_run_options(const std::vector<std::string>& args) {
  RunOptions r;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      r.help = true;
      return r;
    }
    if (a == "--overlapped") {
      r.gvg.overlapped_grid = true;
      continue;
    }
    if (a == "--no-outlier-tests") {
      r.ball.outlier_tests = false;
      continue;
    }
    if (a == "--luma") {
      r.ball.edges.colour = false;
      continue;
    }
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "'");
    static const char* const kValued[] = {"--image", "--algo", "--opt", "--overlay", "--horizon", "--circle",
                                          "--gradient", "--threshold", "--seed", "--max-zeros", "--depth",
                                          "--min-window", "--alpha", "--beta", "--min-radial", "--render",
                                          "--lens", "--ball"};
    bool known = false;
    for (const char* k : kValued) known = known || a == k;
    if (!known) throw UsageError("unknown option '" + a + "'");
    if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
    const std::string& v = args[++i];
    if (a == "--image") r.image = v;
    else if (a == "--overlay") r.overlay = v;
    else if (a == "--algo") {
      if (v == "gvg") r.algo = Algorithm::kGvg;
      else if (v == "ball") r.algo = Algorithm::kBall;
      else throw UsageError("--algo '" + v + "': expected gvg or ball");
    } else if (a == "--opt") set_optimisations(v, r.gvg.optimise);
    else if (a == "--horizon") r.gvg.horizon_row = r.ball.horizon_row = static_cast<int>(whole_number(a, v, 0, kMaxImageSide));
    else if (a == "--circle") {
      double x, y, radius;
      int used = 0;
      if (std::sscanf(v.c_str(), "%lf,%lf,%lf%n", &x, &y, &radius, &used) != 3 || v[used] != '\0' ||
          !(radius > 0) || !std::isfinite(x + y + radius))
        throw UsageError("--circle '" + v + "': expected X,Y,R in pixels, R > 0");
      r.gvg.circle_x = x, r.gvg.circle_y = y, r.gvg.circle_radius = radius;
    } else if (a == "--gradient") {
      if (v == "roberts") r.gvg.gradient = GradientOperator::kRoberts;
      else if (v == "sobel") r.gvg.gradient = GradientOperator::kSobel;
      else throw UsageError("--gradient '" + v + "': expected roberts or sobel");
    } else if (a == "--threshold") {
      int t = static_cast<int>(whole_number(a, v, 1, 4080));
      r.gvg.edge_threshold = t;
      r.ball.edges.threshold = t;
    } else if (a == "--seed") r.gvg.random_seed = static_cast<uint32_t>(whole_number(a, v, 1, 4294967295L));
    else if (a == "--max-zeros") r.ball.max_zero_bins = static_cast<int>(whole_number(a, v, 0, kOrientationBins - 1));
    else if (a == "--depth") r.ball.max_level = static_cast<int>(whole_number(a, v, 0, 8));
    else if (a == "--min-window") r.ball.min_window = static_cast<int>(whole_number(a, v, 2, kMaxImageSide));
    else if (a == "--alpha") r.ball.alpha = real_number(a, v, 0, 10);
    else if (a == "--beta") r.ball.beta = real_number(a, v, 0, 1);
    else if (a == "--min-radial") r.ball.min_radial = real_number(a, v, 0, 1);
    else if (a == "--render") {
      RenderRequest& q = r.render;
      int used = 0;
      if (std::sscanf(v.c_str(), "%lf,%lf,%lf,%lf,%lf%n", &q.x, &q.y, &q.z, &q.yaw_deg, &q.pitch_deg, &used) != 5 ||
          v[used] != '\0' || !std::isfinite(q.x + q.y + q.z + q.yaw_deg + q.pitch_deg) || !(q.z > 0 && q.z < 10) ||
          std::fabs(q.pitch_deg) > 90)
        throw UsageError("--render '" + v + "': expected X,Y,Z,YAW,PITCH (m, degrees; 0 < Z < 10, |PITCH| <= 90)");
      q.on = true;
    } else if (a == "--lens") {
      if (v == "fisheye") r.render.fisheye = true;
      else if (v == "pinhole") r.render.fisheye = false;
      else throw UsageError("--lens '" + v + "': expected pinhole or fisheye");
    } else if (a == "--ball") {
      int used = 0;
      if (std::sscanf(v.c_str(), "%lf,%lf%n", &r.render.ball_x, &r.render.ball_y, &used) != 2 || v[used] != '\0' ||
          !std::isfinite(r.render.ball_x + r.render.ball_y))
        throw UsageError("--ball '" + v + "': expected X,Y (m)");
    }
  }
  if (r.image.empty() == !r.render.on) throw UsageError("one of --image and --render is required");
  return r;
}

RgbImage load_input(RunOptions& r) {
  if (!r.render.on) return read_image(r.image);
  const RenderRequest& q = r.render;
  constexpr double kDeg = 3.14159265358979323846 / 180;
  const world::CameraIntrinsics k = q.fisheye ? vga_fisheye() : vga_pinhole();
  const world::CameraPose pose = world::camera_looking(q.x, q.y, q.z, q.yaw_deg * kDeg, q.pitch_deg * kDeg);
  world::CameraScene scene;
  scene.ball[0] = q.ball_x, scene.ball[1] = q.ball_y;
  if (r.gvg.horizon_row < 0) r.gvg.horizon_row = r.ball.horizon_row = horizon_row(k, pose);
  if (q.fisheye && r.gvg.circle_radius <= 0)
    r.gvg.circle_x = k.cx(), r.gvg.circle_y = k.cy(), r.gvg.circle_radius = k.focal_px() * 1.5707963267948966;
  r.image = "render:" + std::to_string(q.x) + "," + std::to_string(q.y) + "," + std::to_string(q.z);
  return render_view(k, pose, scene);
}

}  // namespace shape
}  // namespace host
