// robot_view: a run in 3D from its scene log (robot_sim --scene FILE):
// the field, the ball, the robot's bodies, and the robot's own camera image
// with vision_fw's regions in a corner. Headless: it renders PNG files.
//
//   robot_view --scene run.scene [--at T | --every S] --png out.png [options]
//
// --at T renders the frame at T s (default: the last); --every S renders one
// frame every S s as out_0000.png, out_0001.png, ...; --follow keeps reading
// a log robot_sim is still writing and re-renders the newest frame to
// --png (watch it with any viewer that reloads) until Ctrl-C.
// Exit status: 0 done, 1 a file could not be read or written, 2 bad arguments.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "host/view/png.hpp"
#include "host/view/render_scene.hpp"
#include "host/view/scene_log.hpp"

namespace {

int usage(const std::string& why) {
  if (!why.empty()) std::fprintf(stderr, "robot_view: %s\n", why.c_str());
  std::fprintf(stderr,
               "usage: robot_view --scene FILE --png OUT.png [--at T | --every S | --follow]\n"
               "                  [--size WxH] [--eye X,Y,Z] [--look X,Y,Z] [--fov DEG] [--fixed]\n"
               "                  [--lens pinhole|fisheye] [--no-inset]\n"
               "  --eye/--look  the viewing camera (default eye 1.2,-1.2,0.9 looking at 0,0,0.3,\n"
               "                both following the robot's trunk unless --fixed)\n");
  return 2;
}

bool number(const char* s, double lo, double hi, double& out) {
  if (!s || !*s) return false;
  char* end = nullptr;
  double v = std::strtod(s, &end);
  if (*end != '\0' || !std::isfinite(v) || v < lo || v > hi) return false;
  out = v;
  return true;
}

bool triple(const char* s, double out[3]) {
  if (!s) return false;
  char extra = 0;
  return std::sscanf(s, "%lf,%lf,%lf%c", &out[0], &out[1], &out[2], &extra) == 3 && std::isfinite(out[0]) &&
         std::isfinite(out[1]) && std::isfinite(out[2]);
}

int render(const host::world::RobotModel& model, const host::view::SceneFrame& f, const host::view::ViewOptions& o,
           const std::string& png) {
  std::string error;
  if (!host::view::write_png(png, host::view::render_frame(model, f, host::world::FieldGeometry{}, o), error)) {
    std::fprintf(stderr, "robot_view: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene, png;
  double at = -1, every = 0;
  bool follow = false;
  host::view::ViewOptions o;
  o.camera.eye[0] = 1.2, o.camera.eye[1] = -1.2, o.camera.eye[2] = 0.9;
  o.camera.target[0] = 0, o.camera.target[1] = 0, o.camera.target[2] = 0.3;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    auto take = [&] { return ++i, v; };
    if (a == "-h" || a == "--help") {
      usage("");
      return 0;
    } else if (a == "--scene" && v) {
      scene = take();
    } else if (a == "--png" && v) {
      png = take();
    } else if (a == "--at") {
      if (!number(take(), 0, 1e6, at)) return usage("--at needs seconds >= 0");
    } else if (a == "--every") {
      if (!number(take(), 0.01, 1e6, every)) return usage("--every needs seconds >= 0.01");
    } else if (a == "--follow") {
      follow = true;
    } else if (a == "--size") {
      int w = 0, h = 0;
      char extra = 0;
      if (!v || std::sscanf(take(), "%dx%d%c", &w, &h, &extra) != 2 || w < 64 || h < 48 || w > 4096 || h > 4096)
        return usage("--size needs WxH, 64x48 to 4096x4096");
      o.width = w, o.height = h;
    } else if (a == "--eye") {
      if (!triple(take(), o.camera.eye)) return usage("--eye needs X,Y,Z in m");
    } else if (a == "--look") {
      if (!triple(take(), o.camera.target)) return usage("--look needs X,Y,Z in m");
    } else if (a == "--fov") {
      if (!number(take(), 5, 150, o.camera.fov_deg)) return usage("--fov needs 5-150 degrees");
    } else if (a == "--fixed") {
      o.follow_robot = false;
    } else if (a == "--lens" && v) {
      std::string l = take();
      if (l != "pinhole" && l != "fisheye") return usage("--lens is pinhole or fisheye");
      o.lens = l == "fisheye" ? host::world::Lens::kFisheye : host::world::Lens::kPinhole;
    } else if (a == "--no-inset") {
      o.camera_inset = false;
    } else {
      return usage(v || a.rfind("--", 0) != 0 ? "unknown argument '" + a + "'" : a + " needs a value");
    }
  }
  if (scene.empty()) return usage("no --scene given");
  if (png.empty()) return usage("no --png given");
  if ((at >= 0) + (every > 0) + follow > 1) return usage("--at, --every and --follow exclude each other");

  host::view::SceneLog log;
  std::string error;
  if (!host::view::read_scene_log(scene, log, error)) {
    std::fprintf(stderr, "robot_view: %s\n", error.c_str());
    return 1;
  }
  host::world::RobotModel model;
  if (!host::world::robot_model(log.robot, model) || model.bodies.size() != log.bodies.size()) {
    std::fprintf(stderr, "robot_view: %s: robot '%s' with %zu bodies is not a model this build knows\n",
                 scene.c_str(), log.robot.c_str(), log.bodies.size());
    return 1;
  }
  if (every > 0) {
    std::string stem = png.size() > 4 && png.compare(png.size() - 4, 4, ".png") == 0 ? png.substr(0, png.size() - 4) : png;
    int n = 0;
    for (double t = log.frames.front().t; t <= log.frames.back().t + 1e-9; t += every, ++n) {
      char name[32];
      std::snprintf(name, sizeof name, "_%04d.png", n);
      if (int status = render(model, *host::view::frame_at(log, t), o, stem + name)) return status;
    }
    std::printf("%d frames: %s_0000.png ...\n", n, stem.c_str());
    return 0;
  }
  if (follow) {
    for (;;) {
      if (int status = render(model, log.frames.back(), o, png)) return status;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      host::view::SceneLog newer;
      if (host::view::read_scene_log(scene, newer, error)) log = std::move(newer);  // a half-written row: keep the last
    }
  }
  const host::view::SceneFrame* f = host::view::frame_at(log, at >= 0 ? at : log.frames.back().t);
  int status = render(model, *f, o, png);
  if (status == 0) std::printf("t %.3f s: %s\n", f->t, png.c_str());
  return status;
}
