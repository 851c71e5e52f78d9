#include "localization_run.hpp"

#include <cmath>
#include <random>

#include "host/localization/particle_filter.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/world/camera.hpp"
#include "vision_fw/colour_lut.hpp"

namespace host {
namespace localization {

using ::world::Point2;
using ::world::Pose2;

namespace {

constexpr double kCameraHeight = 0.5, kCameraPitch = 0.35;

double pan_at(const RunSettings& s, double t) { return s.head_sweep_rad * std::sin(2 * M_PI * t / 4.0); }

Pose2 step_pose(const Pose2& p, double dx, double dy, double dt) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return Pose2{float(p.x + dx * c - dy * s), float(p.y + dx * s + dy * c), ::world::wrap_angle(float(p.theta + dt))};
}

// What the field model shows the camera at `pose` with the head at `pan`.
void model_observations(const RunSettings& s, std::mt19937& rng, const Pose2& pose, double pan, RunStep& step) {
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, 1), any_angle(-M_PI, M_PI);
  for (uint8_t l = 0; l < ::world::kLandmarkCount; ++l) {
    if (l == ::world::kYellowGoal || l == ::world::kBlueGoal) continue;  // the posts, not the centre
    const Point2 at = ::world::landmark_position(l);
    const double bearing = ::world::expected_bearing(pose, at);
    const double distance = std::hypot(at.x - pose.x, at.y - pose.y);
    if (std::fabs(::world::wrap_angle(float(bearing - pan))) > s.fov_rad / 2 || distance > 7.0) continue;
    const double seen = u(rng) < s.outlier_rate ? any_angle(rng) : bearing + s.bearing_sigma * n(rng);
    step.bearings.push_back({l, ::world::wrap_angle(float(seen))});
  }
  if (!s.lines) return;
  for (uint8_t i = 0; i < ::world::kFieldLineCount; ++i) {
    Point2 foot;
    if (!::world::expected_line_foot(pose, ::world::field_line(i), foot)) continue;
    const double distance = std::hypot(foot.x, foot.y), bearing = std::atan2(foot.y, foot.x);
    if (distance < 0.3 || distance > 2.5 || std::fabs(::world::wrap_angle(float(bearing - pan))) > s.fov_rad / 2) continue;
    const double sigma = s.line_sigma * (1 + distance);
    if (u(rng) < s.outlier_rate) foot = Point2{float(foot.x + 1.0 * n(rng)), float(foot.y + 1.0 * n(rng))};
    step.line_feet.push_back(Point2{float(foot.x + sigma * n(rng)), float(foot.y + sigma * n(rng))});
  }
}

double position_error(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

template <typename Estimate>
Errors evaluate(const Run& run, double burn_in_s, Estimate&& estimate_after_step) {
  Errors e;
  double position_sum = 0, heading_sum = 0;
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const Pose2 estimate = estimate_after_step(run.steps[i]);
    const double error = position_error(estimate, run.steps[i].truth);
    e.final_position_m = error;
    if (run.steps[i].time_s < burn_in_s) continue;
    position_sum += error;
    heading_sum += std::fabs(::world::wrap_angle(estimate.theta - run.steps[i].truth.theta));
    e.max_position_m = std::max(e.max_position_m, error);
    ++e.samples;
  }
  if (e.samples) {
    e.mean_position_m = position_sum / e.samples;
    e.mean_heading_rad = heading_sum / e.samples;
  }
  return e;
}

}  // namespace

std::vector<BearingSeen> camera_bearings(const Pose2& pose, double pan, uint32_t seed, ::world::Percept* percept_out) {
  host::world::CameraScene scene;
  scene.ball[0] = 10;  // out of the way: only the landmarks
  const host::world::CameraIntrinsics k = host::world::pinhole_camera();
  host::world::CameraNoise noise;
  noise.seed = seed;
  const host::world::CameraFrame frame =
      host::world::render(k, host::world::camera_looking(pose.x, pose.y, kCameraHeight, pose.theta + pan, kCameraPitch), scene, noise);
  const std::vector<vision_fw::RegionResult> regions = vision::frame_regions(frame, vision_fw::kDefaultLut, 4);
  ::world::CameraGeometry camera = ::world::default_camera_geometry();
  camera.focal_px = float(k.focal_px());
  camera.height_m = float(kCameraHeight);
  camera.pitch_down = float(kCameraPitch);
  camera.pan = float(pan);
  ::world::Percept percept;
  ::world::find_objects(regions.data(), uint8_t(regions.size()), camera, ::world::default_percept_settings(), percept);
  if (percept_out) *percept_out = percept;
  std::vector<BearingSeen> seen;
  for (int g = 0; g < 2; ++g) {
    const ::world::GoalSighting& goal = percept.goal[g];
    const uint8_t centre = g == ::world::kYellowGoalIndex ? ::world::kYellowGoal : ::world::kBlueGoal;
    if (goal.seen && goal.left_post_seen) seen.push_back({uint8_t(centre + 1), goal.left_post_bearing});
    if (goal.seen && goal.right_post_seen) seen.push_back({uint8_t(centre + 2), goal.right_post_bearing});
  }
  if (percept.pole[::world::kPoleYellowBottom].seen) seen.push_back({::world::kPoleYby, percept.pole[::world::kPoleYellowBottom].bearing});
  if (percept.pole[::world::kPoleBlueBottom].seen) seen.push_back({::world::kPoleByb, percept.pole[::world::kPoleBlueBottom].bearing});
  return seen;
}

Run simulate_run(const RunSettings& s) {
  std::mt19937 rng(s.seed);
  std::uniform_real_distribution<double> wx(-2.5, 2.5), wy(-1.6, 1.6);
  std::normal_distribution<double> n(0, 1);
  Run run;
  run.start = Pose2{float(wx(rng)), float(wy(rng)), float(std::uniform_real_distribution<double>(-M_PI, M_PI)(rng))};
  Pose2 truth = run.start;
  Point2 target{float(wx(rng)), float(wy(rng))};
  for (double t = s.step_period_s; t <= s.duration_s; t += s.step_period_s) {
    if (std::hypot(target.x - truth.x, target.y - truth.y) < 0.2) target = Point2{float(wx(rng)), float(wy(rng))};
    // Turn towards the waypoint, walk when roughly facing it.
    const double heading_error = ::world::expected_bearing(truth, target);
    const double turn = std::max(-s.max_turn_rad, std::min(s.max_turn_rad, heading_error));
    const double forward = std::fabs(heading_error) < 0.6 ? s.max_step_m : 0.2 * s.max_step_m;
    const double side = 0.005 * n(rng);
    truth = step_pose(truth, forward, side, turn);
    RunStep step;
    step.time_s = t;
    step.truth = truth;
    // The walking engine reports its commanded step: off by a scale and noise.
    step.reported = ::world::Odometry{float(forward * s.odo_scale * (1 + s.odo_noise * n(rng))),
                                    float(side * s.odo_scale + 0.003 * n(rng)),
                                    float(turn * (1 + s.odo_noise * n(rng)) + 0.01 * n(rng))};
    const double pan = pan_at(s, t);
    if (s.vision == VisionSource::kCamera) step.bearings = camera_bearings(truth, pan, uint32_t(s.seed * 100000 + run.steps.size()));
    else model_observations(s, rng, truth, pan, step);
    run.steps.push_back(std::move(step));
  }
  return run;
}

Errors run_ekf(const Run& run, const RunSettings& settings, double burn_in_s) {
  ::world::EkfNoise noise = ::world::default_ekf_noise();
  noise.bearing_sigma = float(std::max(settings.bearing_sigma, 0.02));
  noise.line_sigma = float(settings.line_sigma * 2.5);
  ::world::PoseEkf ekf;
  ::world::ekf_reset(ekf, run.start, 0.3f, 0.3f);
  return evaluate(run, burn_in_s, [&](const RunStep& step) {
    ::world::ekf_predict(ekf, step.reported, noise);
    for (const BearingSeen& b : step.bearings)
      ::world::ekf_update_bearing(ekf, ::world::landmark_position(b.landmark), float(b.bearing), noise);
    for (const Point2& foot : step.line_feet) ::world::ekf_update_line(ekf, foot, noise);
    return ekf.mean;
  });
}

Errors run_particle_filter(const Run& run, const RunSettings& settings, size_t particles, double burn_in_s) {
  const ::world::EkfNoise noise = ::world::default_ekf_noise();
  ParticleSettings ps;
  ps.particles = particles;
  ParticleFilter pf(ps, settings.seed * 7 + 1);
  pf.reset(run.start, 0.3, 0.3);
  const double bearing_sigma = std::max(settings.bearing_sigma, 0.02), line_sigma = settings.line_sigma * 2.5;
  return evaluate(run, burn_in_s, [&](const RunStep& step) {
    pf.predict(step.reported, noise);
    for (const BearingSeen& b : step.bearings) pf.update_bearing(::world::landmark_position(b.landmark), b.bearing, bearing_sigma);
    for (const Point2& foot : step.line_feet) pf.update_line(foot, line_sigma);
    pf.resample_if_needed();
    return pf.estimate();
  });
}

Errors run_odometry(const Run& run, double burn_in_s) {
  Pose2 pose = run.start;
  return evaluate(run, burn_in_s, [&](const RunStep& step) {
    pose = step_pose(pose, step.reported.dx, step.reported.dy, step.reported.dtheta);
    return pose;
  });
}

}  // namespace localization
}  // namespace host
