#include "host/sim/robot_pty.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "host/bus/pty_bridge.hpp"
#include "host/sim/monitor_file.hpp"
#include "host/sim/report.hpp"
#include "host/sim/robot_rig.hpp"
#include "host/view/scene_log.hpp"

namespace host {

int run_robot_pty(const Options& o) {
  std::unique_ptr<RobotRig> rig;
  try {
    rig = std::make_unique<RobotRig>(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_sim: %s\n", e.what());
    return 1;
  }
  Scheduler& scheduler = rig->scheduler();
  MonitorFile monitor;
  std::string error;
  if (!monitor.open(o.monitor_path, rig->bus(), error)) {
    std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
    return 1;
  }
  view::SceneLogWriter scene;
  if (!o.scene_path.empty() && !scene.open(o.scene_path, rig->model(), error)) {
    std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
    return 1;
  }
  PtyBridge bridge(scheduler, rig->bus(), o.baud_register);
  if (!bridge.open(&error)) {
    std::fprintf(stderr, "robot_sim: --pty: %s\n", error.c_str());
    return 1;
  }
  if (monitor) monitor->add_master(bridge);
  rig->world().start();

  // What the robot did, sampled every 20 ms of simulated time beside the
  // bridge's loop (the scheduler is single-threaded: events, not threads).
  world::Robot& robot = rig->robot();
  const double standing_height = robot.trunk_pose().position[2];
  bool fell = false;
  double fell_at_s = -1;
  constexpr Time kSample = 20 * mcu::host::kMs;
  std::function<void()> sample = [&] {
    double t = mcu::host::seconds(scheduler.now());
    if (!fell && (robot.trunk_tilt_from_vertical() > 45.0 * 3.14159265358979323846 / 180.0 ||
                  robot.trunk_pose().position[2] < 0.5 * standing_height)) {
      fell = true;
      fell_at_s = t;
    }
    if (scene.is_open()) {
      double ball[3];
      rig->world().field().ball_position(ball);
      scene.write(t, robot, ball);
    }
    scheduler.after(kSample, sample);
  };
  scheduler.after(kSample, sample);

  bridge.announce(stdout);
  auto wall_start = std::chrono::steady_clock::now();
  PtyRunOptions run;
  run.duration = static_cast<Time>(std::llround(o.duration_s * 1e12));
  run.stop_on_signals = true;
  PtyRunStats stats = run_pty_bridge(scheduler, bridge, run);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  double sim = mcu::host::seconds(scheduler.now());
  if (monitor) monitor->flush(scheduler.now());
  std::printf("robot_sim: %s on the pty, %.2f s simulated in %.2f s; %s; %llu bytes from the client\n",
              rig->model().name.c_str(), sim, wall, fell ? "fell" : "stayed up",
              static_cast<unsigned long long>(bridge.bytes_to_bus()));
  if (!o.summary_path.empty()) {
    Summary s;
    s.number("sim_time_s", sim);
    s.number("wall_time_s", wall);
    s.number("real_time_factor", wall > 0 ? sim / wall : 0.0);
    s.boolean("fell", fell);
    s.number("fell_at_s", fell_at_s);
    s.number("pty_slips", static_cast<double>(stats.slips));
    s.number("client_bytes", static_cast<double>(bridge.bytes_to_bus()));
    s.text("world", o.world);
    s.text("robot", rig->model().name);
    s.text("backend", o.backend == Backend::kHost ? "host" : "simavr");
    if (!s.write(o.summary_path, error)) {
      std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace host
