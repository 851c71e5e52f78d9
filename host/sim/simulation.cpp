#include "simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/sim/monitor_file.hpp"
#include "host/bus/pty_bridge.hpp"
#include "host/sim/bench_script.hpp"
#include "host/sim/match_run.hpp"
#include "host/sim/provision.hpp"
#include "host/sim/report.hpp"
#include "host/sim/robot_pty.hpp"
#include "host/sim/robot_run.hpp"
#include "host/sim/servo_images.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/world/bench.hpp"
#include "mcu/host/mcu.hpp"

namespace host {

namespace {

using mcu::host::kS;
using mcu::host::kUs;
using mcu::host::Time;

// A 10 cm aluminium horn with a 50 g mass at its end: the bench's load.
constexpr double kBenchLoadKgM2 = 0.05 * 0.1 * 0.1;

std::unique_ptr<mcu::host::Chip> make_chip(const Options& o, const DeviceSpec& d, Scheduler& scheduler,
                                           std::size_t index) {
  std::string name = "servo" + std::to_string(d.id);
  Time phase = static_cast<Time>(index) * 37 * kUs;  // servos do not tick in step
  if (o.backend == Backend::kSimavr)
    return simavr::make_avr_chip(scheduler, o.avr_dir + "/" + servo_image_name(d.kind) + ".elf", name, phase);
  return std::make_unique<mcu::host::Mcu>(scheduler, servo_firmware(d.kind), name, 512, phase);
}

}  // namespace

int run_simulation(const Options& o) {
  if (o.world == "field" && !o.match.empty()) return run_match(o);
  if (o.world == "field") return o.pty ? run_robot_pty(o) : run_robot(o);
  Scheduler scheduler;
  Bus bus(scheduler);
  std::vector<std::unique_ptr<mcu::host::Chip>> chips;
  world::Bench bench(scheduler);
  try {
    for (std::size_t i = 0; i < o.devices.size(); ++i) {
      const DeviceSpec& d = o.devices[i];
      std::string error;
      ServoSettings settings;
      settings.id = d.id;
      settings.baud_register = o.baud_register;
      std::vector<uint8_t> image = provisioned_eeprom(servo_firmware(d.kind), settings, error);
      if (image.empty()) throw std::runtime_error("servo " + std::to_string(d.id) + ": " + error);
      chips.push_back(make_chip(o, d, scheduler, i));
      mcu::host::Chip& chip = *chips.back();
      if (!chip.load_eeprom(image)) throw std::runtime_error(chip.name() + ": EEPROM image does not fit");
      chip.attach(bus);
      models::ServoModelOptions model;
      model.seed = o.seed * 1000 + d.id;
      bench.add(chip, d.kind, kBenchLoadKgM2, models::Load{}, model);
      chip.power_on();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_sim: %s\n", e.what());
    return 1;
  }
  bench.start();

  MonitorFile monitor;
  std::string monitor_error;
  if (!monitor.open(o.monitor_path, bus, monitor_error)) {
    std::fprintf(stderr, "robot_sim: %s\n", monitor_error.c_str());
    return 1;
  }

  auto wall_start = std::chrono::steady_clock::now();
  auto wall_end = wall_start;  // the run only: set before the report's plots
  Summary summary;
  uint64_t failed = 0;
  double worst_error = 0.0;
  if (o.pty) {
    PtyBridge bridge(scheduler, bus, o.baud_register);
    std::string error;
    if (!bridge.open(&error)) {
      std::fprintf(stderr, "robot_sim: --pty: %s\n", error.c_str());
      return 1;
    }
    if (monitor) monitor->add_master(bridge);
    bridge.announce(stdout);
    PtyRunOptions run;
    run.duration = static_cast<Time>(std::llround(o.duration_s * 1e12));
    run.stop_on_signals = true;
    PtyRunStats stats = run_pty_bridge(scheduler, bridge, run);
    wall_end = std::chrono::steady_clock::now();
    summary.number("pty_slips", static_cast<double>(stats.slips));
  } else {
    BusMaster port(scheduler, bus, o.baud_register);
    if (monitor) monitor->add_master(port);
    Master master(port);
    std::vector<uint8_t> ids;
    for (const DeviceSpec& d : o.devices) ids.push_back(d.id);
    CsvLog log;
    std::string error;
    std::string csv = o.log_path;
    if (csv.empty() && !o.plot_dir.empty()) csv = o.plot_dir + "/log.csv";
    if (!o.plot_dir.empty() && !make_directories(o.plot_dir, error)) {
      std::fprintf(stderr, "robot_sim: --plot: %s\n", error.c_str());
      return 1;
    }
    if (!csv.empty()) {
      std::vector<std::string> columns = {"time_s"};
      for (uint8_t id : ids) {
        std::string p = "servo" + std::to_string(id) + "_";
        for (const char* c : {"goal", "position", "speed", "load"}) columns.push_back(p + c);
      }
      if (!log.open(csv, columns, error)) {
        std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
        return 1;
      }
    }
    BenchScript script(scheduler, master, ids);
    script.run(o.duration_s, [&](double t, const std::vector<ServoSample>& samples) {
      std::vector<double> row = {t};
      for (const ServoSample& s : samples) {
        row.insert(row.end(), {double(s.goal), double(s.position), double(s.speed), double(s.load)});
        // Tracking error once a step has had 0.5 s to settle.
        double since_change = std::fmod(t < 3.0 ? (t < 1.5 ? t - 0.2 : t - 1.5) : t - 3.0, 1.5);
        if (s.answered && since_change > 0.5 && t > 0.7)
          worst_error = std::max(worst_error, std::fabs(double(s.goal) - double(s.position)));
      }
      log.row(row);
    });
    wall_end = std::chrono::steady_clock::now();
    failed = script.failed_transactions();
    if (!o.plot_dir.empty()) {
      std::vector<Plot> plots;
      Plot position{"position", "goal and present position", "counts", {}};
      Plot load{"load", "present load", "of 1023", {}};
      for (std::size_t i = 0; i < ids.size(); ++i) {
        int base = 2 + static_cast<int>(i) * 4;
        std::string n = "servo " + std::to_string(ids[i]);
        position.series.push_back({base, n + " goal"});
        position.series.push_back({base + 1, n + " position"});
        load.series.push_back({base + 3, n});
      }
      plots = {position, load};
      log.close();  // gnuplot reads the whole file
      if (!plot_csv(csv, o.plot_dir, plots, error)) std::fprintf(stderr, "robot_sim: --plot: %s\n", error.c_str());
    }
  }
  if (monitor) monitor->flush(scheduler.now());
  double wall_s = std::chrono::duration<double>(wall_end - wall_start).count();
  double sim_s = mcu::host::seconds(scheduler.now());

  std::printf("robot_sim: %.2f s simulated in %.2f s (%.1fx), %zu servo(s) on the %s backend, %llu bus bytes, %llu errors\n",
              sim_s, wall_s, sim_s / wall_s, chips.size(), o.backend == Backend::kHost ? "host" : "simavr",
              static_cast<unsigned long long>(bus.bytes()),
              static_cast<unsigned long long>(bus.collisions() + bus.framing_errors() + failed));
  if (!o.summary_path.empty()) {
    summary.number("sim_time_s", sim_s);
    summary.number("wall_time_s", wall_s);
    summary.number("real_time_factor", wall_s > 0 ? sim_s / wall_s : 0.0);
    summary.boolean("fell", false);  // no robot on the bench
    summary.text("world", o.world);
    summary.text("backend", o.backend == Backend::kHost ? "host" : "simavr");
    summary.number("servos", static_cast<double>(chips.size()));
    summary.number("bus_bytes", static_cast<double>(bus.bytes()));
    summary.number("bus_errors", static_cast<double>(bus.collisions() + bus.framing_errors()));
    summary.number("failed_transactions", static_cast<double>(failed));
    summary.number("max_settled_error_counts", worst_error);
    std::string error;
    if (!summary.write(o.summary_path, error)) {
      std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
      return 1;
    }
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace host
