// robot_sim --world field: a robot of world/robot_model.hpp on the field,
// every servo and both IO boards on one bus (either backend), the scripted
// master (robot_script.hpp) commanding it, the summary, log and plots.
#pragma once
#include <string>
#include <vector>
#include "host/sim/options.hpp"

namespace host {

// The run's figures, also written to the summary.
struct RobotRunResult {
  double sim_time_s = 0, wall_time_s = 0;
  bool fell = false;
  double fell_at_s = -1;
  double trunk_distance_m = 0, max_trunk_tilt_deg = 0;
  double max_imu_error_deg = 0;      // |io_fw pitch/roll - the true trunk's|, after its first 0.5 s
  uint64_t imu_samples = 0;
  uint64_t foot_contact_mismatches = 0;  // control periods whose read contacts differ from ODE's
  uint64_t foot_contact_samples = 0;
  uint64_t bus_bytes = 0, bus_errors = 0, failed_transactions = 0;
  uint64_t physics_steps = 0;
  // The trunk's motion in its own heading, from kMeasureFromS (the walk's
  // start) to the end or the fall: m/s forward, to the left, rad/s.
  double mean_speed_mps = 0, mean_lateral_speed_mps = 0, mean_yaw_rate_rps = 0;
  struct PushResult {
    double time_s = 0, impulse_ns = 0;
    bool survived = false;       // still up at the end of the run
    double max_tilt_deg = 0;     // in the 2 s after it
  };
  std::vector<PushResult> pushes;
  uint32_t steps = 0;            // the walking engine's steps
};
// Where the mean speeds start: the walking engine's crouch and start ramps.
constexpr double kMeasureFromS = 2.0;

// Returns the process exit code (0 ok, 1 a failure, its message on stderr);
// `result` gets the figures when given.
int run_robot(const Options& options, RobotRunResult* result = nullptr);

}  // namespace host
