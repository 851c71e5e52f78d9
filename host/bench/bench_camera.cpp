// bench_camera: the simulated camera's cost for `make bench`
// (docs/camera.md), vision_run's default view (1 m behind the centre spot,
// 0.57 m up, 20 deg down, the ball on the spot), the pinhole, 160x120:
//
//   camera.render_ms             render(): rays, colours, the noisy stream
//   camera.render_blur_still_ms  render_exposed over 15 ms, nothing moving (1 sub-render)
//   camera.render_blur_pan_ms    the same panning at 2 rad/s (the head
//                                following the ball): 3 sub-renders
//   camera.render_blur_fast_ms   panning at 6 rad/s (the neck's top speed)
//                                and the ball rolling at 2 m/s: 4 sub-renders (the cap)
//   camera.blur_*_samples        the sub-renders of each
//
// Prints `RESULT <name> <value> <unit> <limit|null>` lines; other lines are notes.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "host/world/camera.hpp"
#include "host/world/camera_blur.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace host::world;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void result(const char* name, double value, const char* unit) {
  std::printf("RESULT %s %.6g %s null\n", name, value, unit);
}

// Milliseconds a frame, the best of 5 rounds of 20 frames (the least disturbed by the other jobs).
template <typename F>
double ms_a_frame(F frame) {
  double best = 1e9;
  for (int round = 0; round < 5; ++round) {
    const auto t0 = Clock::now();
    for (int i = 0; i < 20; ++i) frame(static_cast<uint32_t>(i));
    best = std::fmin(best, std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / 20);
  }
  return best;
}

}  // namespace

int main() {
  const CameraIntrinsics k = pinhole_camera();
  const CameraPose pose = camera_looking(-1.0, 0.0, 0.57, 0.0, 20 * kDeg);
  CameraScene scene;
  scene.ball[0] = 0.0, scene.ball[1] = 0.0, scene.ball[2] = scene.geometry.ball_diameter / 2;
  volatile uint8_t sink = 0;
  auto time_of = [&](const CameraExposure& e) {
    return ms_a_frame([&](uint32_t seed) {
      CameraNoise noise;
      noise.seed = seed;
      sink = render_exposed(k, pose, scene, e, noise).stream[100];
    });
  };
  result("camera.render_ms", ms_a_frame([&](uint32_t seed) {
           CameraNoise noise;
           noise.seed = seed;
           sink = render(k, pose, scene, noise).stream[100];
         }),
         "ms");
  CameraExposure still;
  still.time_s = kDefaultExposureS;
  result("camera.render_blur_still_ms", time_of(still), "ms");
  CameraExposure pan = still;
  pan.camera.angular[2] = 2.0;
  result("camera.blur_pan_samples", exposure_samples(k, pose, scene, pan), "sub_renders");
  result("camera.render_blur_pan_ms", time_of(pan), "ms");
  CameraExposure fast = still;
  fast.camera.angular[2] = 6.0;
  fast.ball_velocity[1] = 2.0;
  result("camera.blur_fast_samples", exposure_samples(k, pose, scene, fast), "sub_renders");
  result("camera.render_blur_fast_ms", time_of(fast), "ms");
  (void)sink;
  return 0;
}
