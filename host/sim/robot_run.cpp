#include "robot_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/sim/monitor_file.hpp"
#include "host/sim/robot_rig.hpp"
#include "host/sim/report.hpp"
#include "host/sim/robot_script.hpp"
#include "host/view/scene_log.hpp"
#include "host/world/robot_world.hpp"

namespace host {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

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

int run_robot(const Options& o, RobotRunResult* result) {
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
  if (!csv.empty() && !log.open(csv, log_columns(robot), error)) {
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
  RobotScript script(scheduler, master, model, sequence);
  script.run(o.duration_s, [&](double t, const RobotReading& reading) {
    world::Pose trunk = robot.trunk_pose();
    double pitch = 0, roll = 0, com[3];
    robot.trunk_tilt(pitch, roll);
    robot.centre_of_mass(com);
    double tilt = robot.trunk_tilt_from_vertical() * kDeg;
    r.max_trunk_tilt_deg = std::max(r.max_trunk_tilt_deg, tilt);
    if (!r.fell && (tilt > 45.0 || trunk.position[2] < 0.5 * standing_height)) {
      r.fell = true;
      r.fell_at_s = t;
    }
    uint8_t contacts = robot.foot_contact_bits();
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
      double yaw = std::atan2(trunk.rotation[3], trunk.rotation[0]) * kDeg;
      std::vector<double> row = {t,   trunk.position[0], trunk.position[1], trunk.position[2], pitch * kDeg,
                                 roll * kDeg, yaw, com[0], com[1], com[2], double(contacts),
                                 reading.imu_pitch_deg, reading.imu_roll_deg, double(reading.feet_contact)};
      for (std::size_t j = 1; j <= robot.joints(); ++j) row.push_back(robot.joint_angle(j) * kDeg);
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
  double rtf = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;

  std::printf("robot_sim: %s, %.2f s simulated in %.2f s (%.1fx) on the %s backend; %s; max tilt %.1f deg, "
              "IMU error %.2f deg, %llu bus bytes, %llu errors\n",
              model.name.c_str(), r.sim_time_s, r.wall_time_s, rtf, o.backend == Backend::kHost ? "host" : "simavr",
              r.fell ? "fell" : "stayed up", r.max_trunk_tilt_deg, r.max_imu_error_deg,
              static_cast<unsigned long long>(r.bus_bytes),
              static_cast<unsigned long long>(r.bus_errors + r.failed_transactions));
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
    if (!plot_csv(csv, o.plot_dir, {trunk, com, feet, joints}, error))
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
    if (!s.write(o.summary_path, error)) {
      std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
      return 1;
    }
  }
  if (result) *result = r;
  return r.failed_transactions == 0 && r.bus_errors == 0 ? 0 : 1;
}

}  // namespace host
