// The same simulated runs for the CM5's EKF and the host's particle
// filter: a kinematic robot walking on the field from waypoint to waypoint
// (no physics: steps of the walking engine's size), its step reports with
// scale error and noise, and what its camera sees each step, from either
//   - the field model: bearings to the landmarks in the camera's field of
//     view and the feet of the lines in view, with Gaussian noise and
//     occasional outliers; or
//   - the simulated camera (host/world/camera) rendering the robot's view,
//     vision_fw's region growing on it (host/vision/frame_regions) and the
//     world model's post-processing (cm5_os/world/percept): bearings only.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>
#include "cm5_os/world/percept.hpp"
#include "cm5_os/world/pose_ekf.hpp"

namespace host {
namespace localization {

enum class VisionSource { kFieldModel, kCamera };

struct RunSettings {
  uint32_t seed = 1;
  double duration_s = 120;
  double step_period_s = 0.3;  // one step report and one frame a step
  double max_step_m = 0.05;     // about 17 cm/s
  double max_turn_rad = 0.25;
  double odo_scale = 1.08;      // the step reports are 8 % longer than the steps walked
  double odo_noise = 0.10;      // relative, each step
  double bearing_sigma = 0.035;
  double line_sigma = 0.05;     // m at 1 m, growing with distance
  double outlier_rate = 0.03;   // a measurement replaced by a random one
  double head_sweep_rad = 1.2;  // the head pans +-this, a 4 s period
  double fov_rad = 1.1;         // the pinhole's 64 degrees
  bool lines = true;
  VisionSource vision = VisionSource::kFieldModel;
};

struct BearingSeen {
  uint8_t landmark;  // ::world::Landmark
  double bearing;    // robot frame
};

struct RunStep {
  double time_s;
  ::world::Pose2 truth;         // after the step
  ::world::Odometry reported;   // the step as the walking engine reports it
  std::vector<BearingSeen> bearings;
  std::vector<::world::Point2> line_feet;  // robot frame
};

struct Run {
  ::world::Pose2 start;
  std::vector<RunStep> steps;
};

Run simulate_run(const RunSettings& settings);

// The bearings a frame of the simulated camera gives through region
// growing and post-processing, from the robot's true pose and head pan.
std::vector<BearingSeen> camera_bearings(const ::world::Pose2& pose, double pan, uint32_t seed,
                                         ::world::Percept* percept = nullptr);

struct Errors {
  double mean_position_m = 0, max_position_m = 0, mean_heading_rad = 0;
  double final_position_m = 0;
  int samples = 0;
};

// Each filter over a run, errors after `burn_in_s`; both start from the
// true pose with 0.3 m and 0.3 rad of uncertainty.
Errors run_ekf(const Run& run, const RunSettings& settings, double burn_in_s = 10);
Errors run_particle_filter(const Run& run, const RunSettings& settings, size_t particles = 500, double burn_in_s = 10);
// Odometry alone, for scale.
Errors run_odometry(const Run& run, double burn_in_s = 10);

}  // namespace localization
}  // namespace host
