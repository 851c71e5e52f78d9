#include "robot_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/sim/field_picture.hpp"
#include "host/sim/goal_detector.hpp"
#include "host/sim/monitor_file.hpp"
#include "host/sim/play_start.hpp"
#include "host/sim/player_motion.hpp"
#include "host/sim/robot_rig.hpp"
#include "host/sim/report.hpp"
#include "host/sim/robot_script.hpp"
#include "host/sim/walk_motion.hpp"
#include "host/view/scene_log.hpp"
#include "host/world/robot_world.hpp"

namespace host {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

using world::heading;

// The trunk's displacement in its own heading, integrated per period (a
// turning robot's forward speed is along where it faces).
struct HeadingOdometry {
  bool started = false;
  double x = 0, y = 0, yaw = 0, forward = 0, lateral = 0, turned = 0, time = 0;
  void add(const world::Pose& p, double dt) {
    double px = p.position[0], py = p.position[1], h = heading(p);
    if (started) {
      double dx = px - x, dy = py - y, dh = std::remainder(h - yaw, 2 * 3.14159265358979323846);
      double c = std::cos(yaw + dh / 2), s = std::sin(yaw + dh / 2);
      forward += c * dx + s * dy;
      lateral += -s * dx + c * dy;
      turned += dh;
      time += dt;
    }
    started = true;
    x = px, y = py, yaw = h;
  }
};

const char* const kWalkColumns[] = {"walk_phase", "walk_stance_left", "walk_theta_s_deg", "walk_theta_ref_deg",
                                    "walk_beta_deg", "walk_ankle_offset_deg", "walk_stance_change_mm",
                                    "walk_swing_landing_deg", "walk_clearance_deg", "walk_vx_mps",
                                    "left_foot_x_m", "left_foot_y_m", "right_foot_x_m", "right_foot_y_m",
                                    "com_along_m", "left_foot_along_m", "right_foot_along_m",
                                    "walk_energy_error", "walk_step_length_m", "walk_step_foot_height_m",
                                    "imu_pitch_rate_dps", "imu_roll_rate_dps", "walk_sag_deviation_deg",
                                    "walk_sag_level_deg", "walk_sag_catches", "walk_side_catches",
                                    "feet_mean_along_m", "com_ahead_of_feet_mm"};

const char* const kPlayColumns[] = {"ekf_x_m",  "ekf_y_m",       "ekf_theta_deg", "ball_x_m",     "ball_y_m",
                                    "ball_known", "model_ball_x_m", "model_ball_y_m", "role",        "behaviour",
                                    "motion",     "walk_vx_mps",    "walk_vyaw_rps", "walk_phase", "walk_stance_left",
                                    "imu_pitch_rate_dps", "imu_roll_rate_dps", "walk_sag_deviation_deg",
                                    "walk_sag_level_deg", "walk_sag_catches", "walk_side_catches"};

std::vector<std::string> log_columns(const world::Robot& robot) {
  std::vector<std::string> c = {"time_s",          "trunk_x_m",       "trunk_y_m",         "trunk_z_m",
                                "trunk_pitch_deg", "trunk_roll_deg",  "trunk_yaw_deg",     "com_x_m",
                                "com_y_m",         "com_z_m",         "ode_contacts",      "imu_pitch_deg",
                                "imu_roll_deg",    "feet_contacts"};
  for (std::size_t j = 1; j <= robot.joints(); ++j)
    c.push_back("servo" + std::to_string(robot.joint_servo(j)) + "_" + robot.model().bodies[j].name + "_deg");
  return c;
}

}  // namespace

int run_robot(const Options& options, RobotRunResult* result) {
  const bool attacker = options.controller == "attacker";
  Options o = options;
  if (attacker) {  // the scenario's start from the seed, unless given
    const PlayStart drawn = play_start(o.seed);
    if (!o.start_given)
      for (int i = 0; i < 3; ++i) o.start[i] = drawn.robot[i];
    if (!o.ball_given)
      for (int i = 0; i < 2; ++i) o.ball[i] = drawn.ball[i];
  }
  Sequence sequence = Sequence::kScripted;
  if (!parse_sequence(o.script, sequence)) {
    std::fprintf(stderr, "robot_sim: no script '%s'\n", o.script.c_str());
    return 1;
  }
  std::unique_ptr<RobotRig> rig;
  try {
    rig = std::make_unique<RobotRig>(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_sim: %s\n", e.what());
    return 1;
  }
  Scheduler& scheduler = rig->scheduler();
  Bus& bus = rig->bus();
  world::RobotWorld& world = rig->world();
  world::Robot& robot = rig->robot();
  BusMaster& port = rig->port();
  world.field().place_ball(o.ball[0], o.ball[1]);
  world.start();

  MonitorFile monitor;
  std::string monitor_error;
  if (!monitor.open(o.monitor_path, bus, monitor_error)) {
    std::fprintf(stderr, "robot_sim: %s\n", monitor_error.c_str());
    return 1;
  }
  if (monitor) monitor->add_master(port);
  Master master(port);

  std::string error;
  std::string csv = o.log_path;
  if (csv.empty() && !o.plot_dir.empty()) csv = o.plot_dir + "/log.csv";
  if (!o.plot_dir.empty() && !make_directories(o.plot_dir, error)) {
    std::fprintf(stderr, "robot_sim: --plot: %s\n", error.c_str());
    return 1;
  }
  CsvLog log;
  std::vector<std::string> columns = log_columns(robot);
  if (o.controller == "walk") columns.insert(columns.end(), std::begin(kWalkColumns), std::end(kWalkColumns));
  if (attacker) columns.insert(columns.end(), std::begin(kPlayColumns), std::end(kPlayColumns));
  if (!csv.empty() && !log.open(csv, columns, error)) {
    std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
    return 1;
  }
  view::SceneLogWriter scene;
  if (!o.scene_path.empty() && !scene.open(o.scene_path, rig->model(), error)) {
    std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
    return 1;
  }

  RobotRunResult r;
  world::Pose start_pose = robot.trunk_pose();
  double standing_height = start_pose.position[2];
  auto wall_start = std::chrono::steady_clock::now();
  const world::RobotModel& model = rig->model();
  std::unique_ptr<WalkMotion> walker;
  std::unique_ptr<PlayerMotion> player;
  if (attacker) {
    walk::WalkParameters<double> parameters;
    if (!walk_parameters(o.walk_off, o.walk_set, parameters, error)) {
      std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
      return 1;
    }
    PlayerSettings settings;
    settings.seed = o.seed;
    settings.camera_exposure_s = o.camera_exposure_ms / 1000.0;
    settings.start_x = o.start[0];
    settings.start_y = o.start[1];
    settings.start_yaw = o.start[2] / kDeg;
    try {
      player = std::make_unique<PlayerMotion>(robot, world.field(), parameters, settings);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "robot_sim: %s\n", e.what());
      return 1;
    }
    RobotRig* robots = rig.get();
    player->set_vision([robots](const std::vector<uint8_t>& stream) { robots->show_camera(stream); },
                       robots->vision_frame_s(), RobotRig::kVisionId);
  }
  if (o.controller == "walk") {
    walk::WalkParameters<double> parameters;
    if (!walk_parameters(o.walk_off, o.walk_set, parameters, error)) {
      std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
      return 1;
    }
    try {
      walker = std::make_unique<WalkMotion>(model, parameters);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "robot_sim: %s\n", e.what());
      return 1;
    }
    walker->set_command({o.vx, o.vy, o.vyaw});
  }
  for (const PushSpec& p : o.pushes) {
    RobotRunResult::PushResult pr;
    pr.time_s = p.time_s;
    pr.impulse_ns = std::sqrt(p.impulse[0] * p.impulse[0] + p.impulse[1] * p.impulse[1] + p.impulse[2] * p.impulse[2]);
    pr.duration_s = p.duration_s;
    r.pushes.push_back(pr);
  }
  HeadingOdometry odometry;
  // Each push's 2 s before and after (fig. 7.12's speed and heading).
  std::vector<HeadingOdometry> before_push(r.pushes.size()), after_push(r.pushes.size());
  // The walk's figures' sums (RobotRunResult's com_ahead_*, ankle_*, ...).
  struct {
    uint64_t samples = 0, ankle_positive = 0;
    double com_ahead = 0, ankle = 0, com_z_low = 1e9, com_z_high = -1e9;
  } figure;
  Motion* motion = player ? static_cast<Motion*>(player.get()) : walker.get();
  RobotScript script = motion ? RobotScript(scheduler, master, model, *motion) : RobotScript(scheduler, master, model, sequence);
  std::vector<PathPoint> path;
  double walked_from[2] = {start_pose.position[0], start_pose.position[1]};
  bool down = false;
  double pose_error_sum = 0;
  for (int i = 0; i < 3; ++i) r.start[i] = o.start[i];
  for (int i = 0; i < 2; ++i) r.ball_start[i] = o.ball[i];
  uint32_t steps_seen = 0;
  uint16_t sag_seen = 0, side_seen = 0;  // the engine's catch counters last period
  double step_length = 0, step_foot_height = 0;  // the last step's, and its new stance foot's height then
  double lag_deg = 0, lag_sum = 0;               // theta_s - theta_ref last period; its sum at the exchanges
  double foot_rest_z[2] = {0, 0};                // each foot body's height standing at the start
  for (int foot = 0; foot < 2; ++foot)
    foot_rest_z[foot] = robot.body_pose(static_cast<std::size_t>(model.feet[foot].body)).position[2];
  script.run(o.duration_s, [&](double t, const RobotReading& reading) {
    world::Pose trunk = robot.trunk_pose();
    if (player) {
      double ball[3];
      world.field().ball_position(ball);
      const ::world::Pose2& estimate = player->world_model().pose.mean;
      const long period = std::lround(t / RobotScript::kPeriodS);
      if (period % 50 == 0) {  // every 0.5 s, about a gait cycle: the path without the sway
        r.distance_walked_m += std::hypot(trunk.position[0] - walked_from[0], trunk.position[1] - walked_from[1]);
        walked_from[0] = trunk.position[0], walked_from[1] = trunk.position[1];
      }
      if (period % 10 == 0) {  // 10 Hz
        path.push_back({t, trunk.position[0], trunk.position[1], estimate.x, estimate.y, ball[0], ball[1]});
        pose_error_sum += std::hypot(estimate.x - trunk.position[0], estimate.y - trunk.position[1]);
      }
      const double tilt_now = robot.trunk_tilt_from_vertical() * kDeg;
      if (!down && tilt_now > 45.0) {
        down = true;
        ++r.falls;
      } else if (down && tilt_now < 20.0) {
        down = false;
      }
      const GoalSide goal = ball_in_goal(world.field().geometry(), ball);
      if (goal != GoalSide::kNone) {
        r.scored = goal == GoalSide::kYellow;
        r.own_goal = goal == GoalSide::kBlue;
        if (r.scored) r.time_to_score_s = t;
        script.stop();
      } else {
        double at[2] = {ball[0], ball[1]};
        if (ball_back_in(world.field().geometry(), at)) {
          world.field().place_ball(at[0], at[1]);
          ++r.ball_outs;
        }
      }
    }
    double pitch = 0, roll = 0, com[3];
    robot.trunk_tilt(pitch, roll);
    robot.centre_of_mass(com);
    double tilt = robot.trunk_tilt_from_vertical() * kDeg;
    r.max_trunk_tilt_deg = std::max(r.max_trunk_tilt_deg, tilt);
    if (!r.fell && (tilt > 45.0 || trunk.position[2] < 0.5 * standing_height)) {
      r.fell = true;
      r.fell_at_s = t;
      r.fell_pitch_deg = pitch * kDeg;
    }
    if (t >= kMeasureFromS && !r.fell) odometry.add(trunk, RobotScript::kPeriodS);
    for (std::size_t i = 0; i < r.pushes.size() && !r.fell; ++i) {
      const double at = r.pushes[i].time_s;
      if (t >= at - 2.0 && t <= at) before_push[i].add(trunk, RobotScript::kPeriodS);
      if (t >= at && t <= at + 2.0) after_push[i].add(trunk, RobotScript::kPeriodS);
    }
    for (RobotRunResult::PushResult& p : r.pushes)
      if (t >= p.time_s && t <= p.time_s + 2.0) p.max_tilt_deg = std::max(p.max_tilt_deg, tilt);
    uint8_t contacts = robot.foot_contact_bits();
    if (walker || player) {
      // The catches taken this period (a counter below the last: the engine
      // started afresh; the counters wrap at 2^16).
      const walk::WalkState<double>& w = walker ? walker->state() : player->walk_state();
      if (player || !r.fell) {  // the walk's until its fall, the attacker's through its falls
        r.sag_catches += static_cast<uint16_t>(w.sag_catches - (w.sag_catches >= sag_seen ? sag_seen : 0));
        r.side_catches += static_cast<uint16_t>(w.side_catches - (w.side_catches >= side_seen ? side_seen : 0));
      }
      sag_seen = w.sag_catches;
      side_seen = w.side_catches;
    }
    if (walker && walker->state().steps != steps_seen) {
      // An exchange of the legs this period: the step just made (fig. 7.13).
      const walk::WalkState<double>& w = walker->state();
      steps_seen = w.steps;
      const int landed = w.stance == walk::Side::kLeft ? 0 : 1;
      // Along the trunk's heading now (the walk turns a little: along the
      // start's heading the feet's lateral spread would show as an
      // asymmetry of the steps).
      const double hx = trunk.rotation[0], hy = trunk.rotation[3], hn = std::hypot(hx, hy);
      double along[2];
      for (int foot = 0; foot < 2; ++foot) {
        world::Pose f = robot.body_pose(static_cast<std::size_t>(model.feet[foot].body));
        along[foot] = hn > 0 ? (f.position[0] * hx + f.position[1] * hy) / hn : 0.0;
        if (foot == landed) step_foot_height = f.position[2] - foot_rest_z[foot];
      }
      step_length = along[landed] - along[1 - landed];
      if (t >= kMeasureFromS && !r.fell && w.gate >= 1) {
        r.step_lengths.push_back(step_length);
        r.step_times.push_back(t);
        if (((contacts >> (4 * landed)) & 0x0F) == 0) ++r.steps_unlanded;
        if (r.step_times.size() == 1 || lag_deg < r.exchange_lag_least_deg) r.exchange_lag_least_deg = lag_deg;
        lag_sum += lag_deg;
      }
    }
    if (walker) lag_deg = (walker->state().theta_s - walker->state().theta_ref) * kDeg;
    // Along the start's heading (fig. 7.8a): the COM, the feet's mean; and
    // the COM ahead of the feet's mean along the trunk's heading now (the
    // walk turns: 80 deg in 20 s at 0.45 m/s), mm.
    double com_along = 0, foot_along[2] = {0, 0}, feet_along = 0, ahead_mm = 0;
    if (walker) {
      auto ahead = [&](const double* p) {
        return (p[0] - start_pose.position[0]) * start_pose.rotation[0] + (p[1] - start_pose.position[1]) * start_pose.rotation[3];
      };
      com_along = ahead(com);
      double feet[2] = {0, 0};
      for (int foot = 0; foot < 2; ++foot) {
        const world::Pose f = robot.body_pose(static_cast<std::size_t>(model.feet[foot].body));
        foot_along[foot] = ahead(f.position);
        feet_along += 0.5 * foot_along[foot];
        feet[0] += 0.5 * f.position[0], feet[1] += 0.5 * f.position[1];
      }
      const double hx = trunk.rotation[0], hy = trunk.rotation[3], hn = std::hypot(hx, hy);
      if (hn > 0) ahead_mm = ((com[0] - feet[0]) * hx + (com[1] - feet[1]) * hy) / hn * 1000.0;
      const walk::WalkState<double>& w = walker->state();
      if (t >= kMeasureFromS && !r.fell && w.gate >= 1) {
        if (figure.samples == 0 || ahead_mm < r.com_ahead_least_mm) r.com_ahead_least_mm = ahead_mm;
        if (figure.samples == 0 || w.stance_change * 1000.0 < r.stance_change_min_mm) r.stance_change_min_mm = w.stance_change * 1000.0;
        if (figure.samples == 0 || w.stance_change * 1000.0 > r.stance_change_max_mm) r.stance_change_max_mm = w.stance_change * 1000.0;
        figure.com_z_low = std::min(figure.com_z_low, com[2]);
        figure.com_z_high = std::max(figure.com_z_high, com[2]);
        figure.com_ahead += ahead_mm;
        figure.ankle -= w.ankle_offset * kDeg;
        figure.ankle_positive += w.ankle_offset < 0;
        ++figure.samples;
      }
    }
    if (reading.imu_answered && t >= 0.5 && !r.fell) {
      r.max_imu_error_deg = std::max(r.max_imu_error_deg, std::fabs(reading.imu_pitch_deg - pitch * kDeg));
      r.max_imu_error_deg = std::max(r.max_imu_error_deg, std::fabs(reading.imu_roll_deg - roll * kDeg));
      ++r.imu_samples;
    }
    if (reading.feet_answered) {
      ++r.foot_contact_samples;
      if (reading.feet_contact != contacts) ++r.foot_contact_mismatches;
    }
    if (scene.is_open() && std::lround(t / RobotScript::kPeriodS) % 2 == 0) {  // 50 Hz
      double ball[3];
      world.field().ball_position(ball);
      scene.write(t, robot, ball);
    }
    if (log.is_open()) {
      double yaw = heading(trunk) * kDeg;
      std::vector<double> row = {t,   trunk.position[0], trunk.position[1], trunk.position[2], pitch * kDeg,
                                 roll * kDeg, yaw, com[0], com[1], com[2], double(contacts),
                                 reading.imu_pitch_deg, reading.imu_roll_deg, double(reading.feet_contact)};
      for (std::size_t j = 1; j <= robot.joints(); ++j) row.push_back(robot.joint_angle(j) * kDeg);
      if (walker) {
        const walk::WalkState<double>& w = walker->state();
        for (double v : {w.phase, w.stance == walk::Side::kLeft ? 1.0 : 0.0, w.theta_s * kDeg, w.theta_ref * kDeg,
                         w.beta * kDeg, w.ankle_offset * kDeg, w.stance_change * 1000.0, w.swing_landing * kDeg,
                         w.clearance * kDeg, w.vx})
          row.push_back(v);
        double along[3];  // along the start's heading (fig. 7.8a): the COM, the left and the right foot
        along[0] = com_along;
        for (int foot = 0; foot < 2; ++foot) {
          world::Pose f = robot.body_pose(static_cast<std::size_t>(model.feet[foot].body));
          row.push_back(f.position[0]);
          row.push_back(f.position[1]);
          along[1 + foot] = foot_along[foot];
        }
        for (double a : along) row.push_back(a);
        row.push_back(walker->energy_error());
        row.push_back(step_length);
        row.push_back(step_foot_height);
        row.push_back(reading.imu_pitch_rate_dps);
        row.push_back(reading.imu_roll_rate_dps);
        row.push_back(w.sag_deviation * kDeg);
        row.push_back(w.sag_level * kDeg);
        row.push_back(w.sag_catches);
        row.push_back(w.side_catches);
        row.push_back(feet_along);
        row.push_back(ahead_mm);
      }
      if (player) {
        const ::world::WorldModel& w = player->world_model();
        double ball[3];
        world.field().ball_position(ball);
        for (double v : {double(w.pose.mean.x), double(w.pose.mean.y), double(w.pose.mean.theta) * kDeg, ball[0],
                         ball[1], w.ball.known ? 1.0 : 0.0, double(w.ball.field.x), double(w.ball.field.y),
                         double(csbp::role_status(player->planner().role).scenario),
                         double(csbp::behaviour_status(player->planner().behaviour).scenario),
                         double(csbp::motion_status(player->planner().motion).scenario),
                         player->walk_state().vx, player->walk_state().vyaw})
          row.push_back(v);
        const walk::WalkState<double>& ws = player->walk_state();
        for (double v : {ws.phase, ws.stance == walk::Side::kLeft ? 1.0 : 0.0, reading.imu_pitch_rate_dps,
                         reading.imu_roll_rate_dps, ws.sag_deviation * kDeg, ws.sag_level * kDeg, double(ws.sag_catches),
                         double(ws.side_catches)})
          row.push_back(v);
      }
      log.row(row);
    }
  });
  auto wall_end = std::chrono::steady_clock::now();
  if (monitor) monitor->flush(scheduler.now());
  world::Pose end_pose = robot.trunk_pose();
  r.trunk_distance_m = std::hypot(end_pose.position[0] - start_pose.position[0], end_pose.position[1] - start_pose.position[1]);
  r.sim_time_s = mcu::host::seconds(scheduler.now());
  r.wall_time_s = std::chrono::duration<double>(wall_end - wall_start).count();
  r.bus_bytes = bus.bytes();
  r.bus_errors = bus.collisions() + bus.framing_errors();
  r.failed_transactions = script.failed_transactions();
  r.physics_steps = world.steps();
  if (odometry.time > 0) {
    r.mean_speed_mps = odometry.forward / odometry.time;
    r.mean_lateral_speed_mps = odometry.lateral / odometry.time;
    r.mean_yaw_rate_rps = odometry.turned / odometry.time;
  }
  for (std::size_t i = 0; i < r.pushes.size(); ++i) {
    RobotRunResult::PushResult& p = r.pushes[i];
    p.survived = !r.fell;
    if (before_push[i].time > 0) p.speed_before_mps = before_push[i].forward / before_push[i].time;
    if (after_push[i].time > 0) p.speed_after_mps = after_push[i].forward / after_push[i].time;
    p.turn_after_deg = after_push[i].turned * kDeg;
    double before = 0, after = 0;
    int n_before = 0, n_after = 0;
    for (std::size_t k = 0; k < r.step_times.size(); ++k) {
      const double at = r.step_times[k];
      if (at >= p.time_s - 2.0 && at < p.time_s) before += r.step_lengths[k], ++n_before;
      if (at >= p.time_s && at <= p.time_s + 2.0) after += r.step_lengths[k], ++n_after;
    }
    if (n_before) p.step_before_m = before / n_before;
    if (n_after) p.step_after_m = after / n_after;
  }
  if (!r.step_times.empty()) r.exchange_lag_mean_deg = lag_sum / r.step_times.size();
  if (figure.samples) {
    r.com_ahead_mean_mm = figure.com_ahead / figure.samples;
    r.ankle_torque_mean_deg = figure.ankle / figure.samples;
    r.ankle_torque_positive_share = static_cast<double>(figure.ankle_positive) / figure.samples;
    r.com_height_range_mm = (figure.com_z_high - figure.com_z_low) * 1000.0;
  }
  if (walker) r.steps = walker->state().steps;
  if (player) {
    r.steps = player->walk_state().steps;
    r.frames = player->frames();
    r.frames_with_ball = player->frames_with_ball();
    const PlayerMotion::VisionBusStats& v = player->vision_bus();
    r.vision_renders = v.renders;
    r.vision_unanswered = v.unanswered;
    r.vision_torn = v.torn;
    r.vision_late_lines = v.late_lines;
    if (!v.set_up) {
      std::fprintf(stderr, "robot_sim: the vision module (id %d) did not answer at the start\n", RobotRig::kVisionId);
      ++r.failed_transactions;
    }
    r.kick_cycles = player->keyframe_cycles();
    double ball[3];
    world.field().ball_position(ball);
    r.ball_end[0] = ball[0];
    r.ball_end[1] = ball[1];
    r.ball_travel_m = std::hypot(ball[0] - o.ball[0], ball[1] - o.ball[1]);
    if (!path.empty()) r.pose_error_m = pose_error_sum / path.size();
  }
  // 10 bits a byte (8N1) at the bus's rate.
  if (r.sim_time_s > 0)
    r.bus_load_pct = 100.0 * r.bus_bytes * 10.0 / (2000000.0 / (o.baud_register + 1)) / r.sim_time_s;
  double rtf = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;

  std::printf("robot_sim: %s, %.2f s simulated in %.2f s (%.1fx) on the %s backend; %s; max tilt %.1f deg, "
              "IMU error %.2f deg, %llu bus bytes, %llu errors\n",
              model.name.c_str(), r.sim_time_s, r.wall_time_s, rtf, o.backend == Backend::kHost ? "host" : "simavr",
              r.fell ? "fell" : "stayed up", r.max_trunk_tilt_deg, r.max_imu_error_deg,
              static_cast<unsigned long long>(r.bus_bytes),
              static_cast<unsigned long long>(r.bus_errors + r.failed_transactions));
  if (walker)
    std::printf("robot_sim: walk %.3f m/s forward, %.3f m/s left, %.3f rad/s (from %.0f s), %u steps\n",
                r.mean_speed_mps, r.mean_lateral_speed_mps, r.mean_yaw_rate_rps, kMeasureFromS, r.steps);
  if (player)
    std::printf("robot_sim: attacker from (%.2f, %.2f, %.0f deg), ball from (%.2f, %.2f): %s%s%.1f s, walked %.2f m, "
                "%u falls, %u outs, ball moved %.2f m; %u frames over the bus of %u renders, the ball in %u; bus load %.1f %%\n",
                r.start[0], r.start[1], r.start[2], r.ball_start[0], r.ball_start[1],
                r.scored ? "scored at " : r.own_goal ? "own goal at " : "no goal in ", "",
                r.scored || r.own_goal ? r.sim_time_s : o.duration_s, r.distance_walked_m, r.falls, r.ball_outs, r.ball_travel_m,
                r.frames, r.vision_renders, r.frames_with_ball, r.bus_load_pct);
  if (!csv.empty()) log.close();
  if (!o.plot_dir.empty()) {
    Plot trunk{"trunk", "trunk tilt: true and io_fw's estimate", "deg", {{5, "true pitch"}, {12, "io_fw pitch"},
                                                                          {6, "true roll"}, {13, "io_fw roll"}}};
    Plot com{"com", "centre of mass", "m", {{8, "x"}, {9, "y"}, {10, "z"}}};
    Plot feet{"contacts", "foot contacts: ODE and the feet board", "bits", {{11, "ODE"}, {14, "feet board"}}};
    Plot joints{"joints", "leg joint angles", "deg", {}};
    for (std::size_t j = 1; j <= robot.joints(); ++j) {
      const std::string& n = model.bodies[j].name;
      if (n.compare(0, 6, "right_") == 0 || n.compare(0, 5, "left_") == 0)
        if (n.find("arm") == std::string::npos && n.find("shoulder") == std::string::npos)
          joints.series.push_back({static_cast<int>(14 + j), n});
    }
    std::vector<Plot> plots = {trunk, com, feet, joints};
    if (player) {
      const int c = static_cast<int>(15 + robot.joints());  // the first play column
      plots.push_back({"play_pose", "trunk: true and the world model's (EKF)", "m, deg/100",
                       {{2, "true x"}, {3, "true y"}, {c, "EKF x"}, {c + 1, "EKF y"}}});
      plots.push_back({"play_ball", "ball: true and the world model's (field frame)", "m",
                       {{c + 3, "true x"}, {c + 4, "true y"}, {c + 6, "model x"}, {c + 7, "model y"}}});
      plots.push_back({"play_layers", "CSBP: role, behaviour, motion (ids.hpp)", "id",
                       {{c + 8, "role"}, {c + 9, "behaviour"}, {c + 10, "motion"}}});
      std::string picture_error;
      char title[160];
      std::snprintf(title, sizeof title, "attacker, seed %llu: %s", static_cast<unsigned long long>(o.seed),
                    r.scored ? ("scored at " + std::to_string(r.time_to_score_s).substr(0, 5) + " s").c_str() : "no goal");
      if (!write_field_picture(world.field().geometry(), path, o.plot_dir, title, picture_error))
        std::fprintf(stderr, "robot_sim: --plot: %s\n", picture_error.c_str());
    }
    if (walker) {
      // The walk's figures (docs/walking.md): thesis figs. 7.8-7.10, 7.14.
      const int w = static_cast<int>(15 + robot.joints());  // the first walk column
      plots.push_back({"walk_com_feet", "COM and feet along the walk (fig. 7.8a)", "m",
                       {{w + 14, "COM"}, {w + 15, "left foot"}, {w + 16, "right foot"}, {w + 26, "feet's mean"}}});
      // Fig. 7.8a's lag at a scale that shows it: the COM less the feet's
      // mean along the trunk's heading, and the trunk's pitch (+ forward):
      // open loop it falls back.
      plots.push_back({"walk_com_lag", "COM ahead of the feet's mean (fig. 7.8a/7.9a) and trunk pitch", "mm, deg",
                       {{w + 27, "COM - feet's mean (mm)"}, {5, "trunk pitch (deg)"}}});
      plots.push_back({"walk_stance_angle", "stance angle, reference and ankle offset (eq. 7.28, fig. 7.10)", "deg",
                       {{w + 2, "theta_s"}, {w + 3, "theta_ref"}, {w + 5, "ankle offset (-tau_s)"}, {w + 7, "swing landing"}}});
      plots.push_back({"walk_leg_length", "stance leg length change (eq. 7.31, fig. 7.14a) and clearance", "mm, deg",
                       {{w + 6, "stance change (mm)"}, {w + 8, "clearance (deg)"}, {w + 4, "beta (deg)"}}});
      // Fig. 7.11's energy error and the landing it sets; fig. 7.13's steps.
      plots.push_back({"walk_energy", "low-passed energy error of the stance (fig. 7.11)", "rad^2/s^2",
                       {{w + 17, "energy error"}}});
      plots.push_back({"walk_steps", "each step at the exchange (fig. 7.13): its length, the new stance foot's height", "m",
                       {{w + 18, "step length"}, {w + 19, "landing foot above its rest"}}});
      // Figs. 7.10 and 7.14a over a few steps: around the first push, up to
      // the fall, or 10-12 s.
      double from = 10, to = 12;
      if (!r.pushes.empty()) from = r.pushes[0].time_s - 1, to = r.pushes[0].time_s + 2;
      else if (r.fell) from = std::max(0.0, r.fell_at_s - 3), to = r.fell_at_s;
      Plot ankle{"walk_ankle", "stance angle, reference and eq. 7.28's tau_s = k_p (theta_ref - theta_s) over a few steps (fig. 7.10)", "deg",
                 {{w + 2, "theta_s"}, {w + 3, "theta_ref"}, {w + 5, "tau_s (-offset)", -1}}};
      Plot length{"walk_stance_length", "stance leg length change over a few steps (eq. 7.31, fig. 7.14a)", "mm, deg",
                  {{w + 6, "stance change (mm)"}, {w + 2, "theta_s (deg)"}, {w + 1, "left stance (x5)", 5}}};
      ankle.from_s = length.from_s = from;
      ankle.to_s = length.to_s = to;
      plots.push_back(ankle);
      plots.push_back(length);
    }
    if (!plot_csv(csv, o.plot_dir, plots, error))
      std::fprintf(stderr, "robot_sim: --plot: %s\n", error.c_str());
  }
  if (!o.summary_path.empty()) {
    Summary s;
    s.number("sim_time_s", r.sim_time_s);
    s.number("wall_time_s", r.wall_time_s);
    s.number("real_time_factor", rtf);
    s.boolean("fell", r.fell);
    s.number("fell_at_s", r.fell_at_s);
    s.number("trunk_distance_m", r.trunk_distance_m);
    s.number("max_trunk_tilt_deg", r.max_trunk_tilt_deg);
    s.number("bus_bytes", static_cast<double>(r.bus_bytes));
    s.number("bus_errors", static_cast<double>(r.bus_errors));
    s.number("failed_transactions", static_cast<double>(r.failed_transactions));
    s.number("max_imu_error_deg", r.max_imu_error_deg);
    s.number("foot_contact_mismatches", static_cast<double>(r.foot_contact_mismatches));
    s.number("foot_contact_samples", static_cast<double>(r.foot_contact_samples));
    s.number("physics_steps", static_cast<double>(r.physics_steps));
    s.text("world", o.world);
    s.text("robot", model.name);
    s.text("script", o.script);
    s.text("backend", o.backend == Backend::kHost ? "host" : "simavr");
    s.number("seed", static_cast<double>(o.seed));
    s.text("controller", o.controller);
    s.number("mean_speed_mps", r.mean_speed_mps);
    s.number("mean_lateral_speed_mps", r.mean_lateral_speed_mps);
    s.number("mean_yaw_rate_rps", r.mean_yaw_rate_rps);
    s.number("walk_steps", r.steps);
    s.number("walk_sag_catches", r.sag_catches);
    s.number("walk_side_catches", r.side_catches);
    if (walker) {
      // Fig. 7.13: the steps' mean length, their asymmetry (the mean change
      // from one step to the next), the steps under half the mean (not a
      // full step), the exchanges with the new stance foot in the air.
      double sum = 0, change = 0;
      uint32_t shortened = 0;
      for (std::size_t i = 0; i < r.step_lengths.size(); ++i) {
        sum += r.step_lengths[i];
        if (i > 0) change += std::fabs(r.step_lengths[i] - r.step_lengths[i - 1]);
      }
      const double mean = r.step_lengths.empty() ? 0.0 : sum / r.step_lengths.size();
      for (double l : r.step_lengths) shortened += l < 0.5 * mean;
      s.number("steps_measured", static_cast<double>(r.step_lengths.size()));
      s.number("step_length_mean_m", mean);
      s.number("step_length_change_mean_m", r.step_lengths.size() > 1 ? change / (r.step_lengths.size() - 1) : 0.0);
      s.number("steps_short", shortened);
      s.number("steps_unlanded", r.steps_unlanded);
      // The figures' (docs/walking.md): figs. 7.8-7.10, 7.14.
      s.number("fell_pitch_deg", r.fell_pitch_deg);
      s.number("exchange_lag_mean_deg", r.exchange_lag_mean_deg);
      s.number("exchange_lag_least_deg", r.exchange_lag_least_deg);
      s.number("com_ahead_of_feet_mean_mm", r.com_ahead_mean_mm);
      s.number("com_ahead_of_feet_least_mm", r.com_ahead_least_mm);
      s.number("ankle_torque_mean_deg", r.ankle_torque_mean_deg);
      s.number("ankle_torque_positive_share", r.ankle_torque_positive_share);
      s.number("stance_change_min_mm", r.stance_change_min_mm);
      s.number("stance_change_max_mm", r.stance_change_max_mm);
      s.number("com_height_range_mm", r.com_height_range_mm);
    }
    if (player) {
      s.boolean("scored", r.scored);
      s.number("time_to_score_s", r.scored ? r.time_to_score_s : NAN);
      s.boolean("own_goal", r.own_goal);
      s.number("distance_walked_m", r.distance_walked_m);
      s.number("falls", r.falls);
      s.number("ball_outs", r.ball_outs);
      s.number("start_x_m", r.start[0]);
      s.number("start_y_m", r.start[1]);
      s.number("start_yaw_deg", r.start[2]);
      s.number("ball_start_x_m", r.ball_start[0]);
      s.number("ball_start_y_m", r.ball_start[1]);
      s.number("ball_end_x_m", r.ball_end[0]);
      s.number("ball_end_y_m", r.ball_end[1]);
      s.number("vision_frames", r.frames);
      s.number("vision_frames_with_ball", r.frames_with_ball);
      s.number("vision_renders", r.vision_renders);
      s.number("vision_polls_unanswered", r.vision_unanswered);
      s.number("vision_frames_torn", r.vision_torn);
      s.number("vision_late_lines", r.vision_late_lines);
      s.number("keyframe_cycles", r.kick_cycles);
      s.number("mean_pose_error_m", r.pose_error_m);
    }
    s.number("bus_load_pct", r.bus_load_pct);
    int survived = 0;
    for (std::size_t i = 0; i < r.pushes.size(); ++i) {
      const RobotRunResult::PushResult& p = r.pushes[i];
      std::string key = "push" + std::to_string(i + 1) + "_";
      s.number(key + "time_s", p.time_s);
      s.number(key + "impulse_ns", p.impulse_ns);
      s.number(key + "duration_s", p.duration_s);
      s.boolean(key + "survived", p.survived);
      s.number(key + "max_tilt_deg", p.max_tilt_deg);
      if (walker) {  // fig. 7.12
        s.number(key + "speed_before_mps", p.speed_before_mps);
        s.number(key + "speed_after_mps", p.speed_after_mps);
        s.number(key + "turn_after_deg", p.turn_after_deg);
        s.number(key + "step_before_m", p.step_before_m);
        s.number(key + "step_after_m", p.step_after_m);
      }
      survived += p.survived;
    }
    s.number("pushes", static_cast<double>(r.pushes.size()));
    s.number("pushes_survived", survived);
    if (!s.write(o.summary_path, error)) {
      std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
      return 1;
    }
  }
  if (result) *result = r;
  return r.failed_transactions == 0 && r.bus_errors == 0 ? 0 : 1;
}

}  // namespace host
