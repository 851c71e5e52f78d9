// bench_world: the world model's and the CSBP image's figures for `make
// bench` (docs/world_model.md, docs/csbp.md):
//
//   world.odometry_pose_error_m     odometry alone, mean position error
//   world.ekf_pose_error_m          the CM5's EKF (cm5_os/world/pose_ekf)
//   world.pf_pose_error_m           the host's particle filter, 500 particles
//                                   the three over the same 5 runs of 120 s,
//                                   bearings and line feet from the field model
//   world.ekf_camera_pose_error_m   the same filters on 2 runs of 40 s whose
//   world.pf_camera_pose_error_m    bearings come from the simulated camera
//                                   through vision_fw's region growing
//   world.ekf_step_us, world.pf_step_us   host time of one step (predict and
//                                   the frame's updates), -O3
//   cm5_csbp.*_cycles               ATmega128 cycles in simavr of an EKF
//                                   prediction, bearing and line update, a
//                                   frame's post-processing, a status packet
//   cm5_csbp.<thread>_stack_bytes   the CSBP engines' stack high-water marks
//                                   on the ATmega128 (limit: the stack's size)
//
// Prints `RESULT <name> <value> <unit> <limit|null>` lines; other lines are notes.
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <memory>

#include "host/localization/localization_run.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/probe.hpp"
#include "tests/avr/cm5_csbp/report.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace loc = host::localization;

void result(const char* name, double value, const char* unit, double limit = NAN) {
  if (std::isnan(limit)) std::printf("RESULT %s %.6g %s null\n", name, value, unit);
  else std::printf("RESULT %s %.6g %s %.6g\n", name, value, unit, limit);
}

void filters(loc::VisionSource vision, int runs, double duration_s, const char* ekf_name, const char* pf_name,
             const char* odo_name) {
  double odo = 0, ekf = 0, pf = 0, ekf_s = 0, pf_s = 0;
  size_t steps = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    loc::RunSettings s;
    s.seed = uint32_t(seed);
    s.duration_s = duration_s;
    s.vision = vision;
    const loc::Run run = loc::simulate_run(s);
    steps += run.steps.size();
    odo += loc::run_odometry(run).mean_position_m;
    Clock::time_point t = Clock::now();
    ekf += loc::run_ekf(run, s).mean_position_m;
    ekf_s += std::chrono::duration<double>(Clock::now() - t).count();
    t = Clock::now();
    pf += loc::run_particle_filter(run, s, 500).mean_position_m;
    pf_s += std::chrono::duration<double>(Clock::now() - t).count();
  }
  if (odo_name) result(odo_name, odo / runs, "m");
  result(ekf_name, ekf / runs, "m", 0.25);
  result(pf_name, pf / runs, "m", 0.25);
  if (vision == loc::VisionSource::kFieldModel) {
    result("world.ekf_step_us", ekf_s * 1e6 / steps, "us");
    result("world.pf_step_us", pf_s * 1e6 / steps, "us");
  }
}

void csbp_image() {
  const std::string elf = host::simavr::avr_image_dir() + "/cm5_csbp.elf";
  const auto symbols = host::simavr::data_symbols(elf);
  if (!symbols.count("cm5_csbp")) {
    std::printf("no cm5_csbp in %s\n", elf.c_str());
    return;
  }
  mcu::host::Scheduler scheduler;
  host::simavr::AvrChip chip(scheduler, elf, "cm5");
  chip.power_on();
  scheduler.run_until(scheduler.now() + 8000 * mcu::host::kMs);  // past the fall and the getting up
  const uint16_t base = symbols.at("cm5_csbp");
  auto u16 = [&](size_t o) { return unsigned(chip.data(uint16_t(base + o)) | chip.data(uint16_t(base + o + 1)) << 8); };
  auto u32 = [&](size_t o) { return u16(o) | u16(o + 2) << 16; };
  result("cm5_csbp.ekf_predict_cycles", u32(offsetof(Cm5CsbpReport, ekf_predict_cycles)), "cycles");
  result("cm5_csbp.ekf_bearing_cycles", u32(offsetof(Cm5CsbpReport, ekf_bearing_cycles)), "cycles");
  result("cm5_csbp.ekf_line_cycles", u32(offsetof(Cm5CsbpReport, ekf_line_cycles)), "cycles");
  result("cm5_csbp.find_objects_cycles", u32(offsetof(Cm5CsbpReport, find_objects_cycles)), "cycles");
  result("cm5_csbp.status_packet_cycles", u32(offsetof(Cm5CsbpReport, status_packet_cycles)), "cycles");
  const char* names[kStackCount] = {"motion", "behaviour", "role", "strategy", "feeder"};
  for (int i = 0; i < kStackCount; ++i) {
    const std::string name = std::string("cm5_csbp.") + names[i] + "_stack_bytes";
    result(name.c_str(), u16(offsetof(Cm5CsbpReport, stack_used) + 2 * i), "bytes",
           u16(offsetof(Cm5CsbpReport, stack_size) + 2 * i));
  }
}

}  // namespace

int main() {
  filters(loc::VisionSource::kFieldModel, 5, 120, "world.ekf_pose_error_m", "world.pf_pose_error_m",
          "world.odometry_pose_error_m");
  filters(loc::VisionSource::kCamera, 2, 40, "world.ekf_camera_pose_error_m", "world.pf_camera_pose_error_m", nullptr);
  csbp_image();
  return 0;
}
