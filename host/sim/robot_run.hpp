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
    double time_s = 0, impulse_ns = 0, duration_s = 0;
    bool survived = false;       // still up at the end of the run
    double max_tilt_deg = 0;     // in the 2 s after it
    // --controller walk (fig. 7.12): the forward speed (m/s, along the
    // heading) and the steps' mean length (m) in the 2 s before it and the
    // 2 s after (to a fall), and the heading's change over those 2 s (deg).
    double speed_before_mps = 0, speed_after_mps = 0, turn_after_deg = 0;
    double step_before_m = 0, step_after_m = 0;
  };
  std::vector<PushResult> pushes;
  uint32_t steps = 0;            // the walking engine's steps
  // The catches the engine took over the run (the sagittal and the lateral
  // catch; the attacker's engine starts afresh after each stand-up: summed).
  uint32_t sag_catches = 0, side_catches = 0;
  // --controller walk: each step's length from kMeasureFromS to the fall, m
  // along the trunk's heading from the old stance foot to the new one (the
  // swing foot that just came down) at the exchange of the legs; and the
  // exchanges at which that foot was not on the ground (ODE's contacts):
  // fig. 7.13's two deficiencies (docs/walking.md).
  std::vector<double> step_lengths;
  std::vector<double> step_times;  // s, each of step_lengths'
  uint32_t steps_unlanded = 0;
  // --controller walk, from kMeasureFromS to the fall (docs/walking.md's
  // figures): the trunk's pitch at the fall (deg, + forward: fig. 7.8's
  // fall backwards is -); the COM ahead of the feet's mean (fig. 7.8a's
  // reference) along the trunk's heading, mm, its mean and its least (the
  // most behind); eq. 7.28's torque, k_p (theta_ref - theta_s) (fig. 7.10;
  // the engine's ankle offset is its negative), its mean (deg of offset)
  // and the share of periods it is positive; eq. 7.31's stance leg change (fig.
  // 7.14a), its largest either way (mm), and the COM's height range (mm).
  double fell_pitch_deg = 0;
  // The phase error at each exchange of the legs (fig. 7.8's lost
  // synchronisation): theta_s - theta_ref just before it, deg (- the body
  // behind the pattern), its mean and its least.
  double exchange_lag_mean_deg = 0, exchange_lag_least_deg = 0;
  double com_ahead_mean_mm = 0, com_ahead_least_mm = 0;
  double ankle_torque_mean_deg = 0, ankle_torque_positive_share = 0;
  double stance_change_min_mm = 0, stance_change_max_mm = 0, com_height_range_mm = 0;
  // --controller attacker (docs/playing.md).
  bool scored = false;           // the ball wholly in the yellow goal (goal_detector.hpp)
  bool own_goal = false;         // ... or in the blue one
  double time_to_score_s = -1;
  double distance_walked_m = 0;  // the trunk's path over the carpet, sampled every 0.5 s (about a gait cycle)
  uint32_t falls = 0;            // times the trunk went past 45 degrees (and got up again for the next)
  uint32_t ball_outs = 0;        // times the referee put the ball back (goal_detector.hpp)
  double bus_load_pct = 0;       // bytes on the bus times 10 bits over the baud rate, over the sim time
  double start[3] = {0, 0, 0}, ball_start[2] = {0, 0};  // m, m, deg; m
  double ball_end[2] = {0, 0};
  double ball_travel_m = 0;      // start to end
  uint32_t frames = 0, frames_with_ball = 0, kick_cycles = 0;
  // The vision module on the bus (PlayerMotion::VisionBusStats): renders
  // shown to it, polls it left unanswered, frames lost to a torn read, its
  // late_lines; `frames` above are those read over the bus and seen.
  uint32_t vision_renders = 0, vision_unanswered = 0, vision_torn = 0, vision_late_lines = 0;
  double pose_error_m = 0;       // world model's pose against the truth, mean over the run
};
// Where the mean speeds start: the walking engine's crouch and start ramps.
constexpr double kMeasureFromS = 2.0;

// Returns the process exit code (0 ok, 1 a failure, its message on stderr);
// `result` gets the figures when given.
int run_robot(const Options& options, RobotRunResult* result = nullptr);

}  // namespace host
