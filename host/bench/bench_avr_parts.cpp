// vision_fw and cm5_os on their real images in simavr:
//   vision_fw.regions_cycles_per_frame (the camera on a busy view),
//     vision_fw.grid_cycles_per_frame (its built-in test pattern; target
//     533,000 = 30 fps), vision_fw.regions_longest_line_cycles
//     (READ Line and one line's growing: the camera's line period must be longer),
//     vision_fw.edges_cycles_per_frame (edge clustering's C on the ATmega128
//     test image tests/avr/vision_edges_bench, the raw line in RAM)
//   vision_fw_edges.cycles_per_frame (the module's edges image, vision_fw_edges,
//     on the busy view at its camera clock, the segments read over the bus: the
//     PB2-high cycles of a frame of segments, all its bands),
//     vision_fw_edges.camera_frames_per_frame (the camera frames it spanned),
//     vision_fw_edges.longest_line_cycles, the same on vision_run's default
//     view (vision_fw_edges.default_view_*: lines that outlast a camera line)
//   vision_fw.lut_upload_ms (the LUT upload over the bus at 1 Mbps, return
//     delay 250, the camera running: simulated time; simavr's SPM takes no
//     time, the chip adds some 9 ms a page)
//   cm5_os.context_switch_cycles (a yield() to the other thread, end to
//     end; target 120), cm5_os.preempt_switch_cycles, cm5_os.ram_per_thread_bytes,
//     cm5_os.irq_off_max_cycles (the longest wait of a Timer1 compare
//     interrupt, its entry included; limit 320: two USART bytes at 1 Mbps)
//   cm5_os.control_jitter_us (the cm5_os image as bus master of three
//     servo_fw and an io_fw in simavr, reading without pause: the largest
//     deviation of a SYNC_WRITE-to-SYNC_WRITE period from 10 ms over 3 s)
//   RESULT <name> <value> <unit> <limit|null>
// Run from the repo root (build/avr or $FUMANOID_AVR_DIR).
#include <cstddef>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "cm5_os/os/config.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/sim/cm5_rig.hpp"
#include "host/simavr/probe.hpp"
#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/lut_upload.hpp"
#include "host/vision/simavr_frames.hpp"
#include "host/world/camera.hpp"
#include "tests/avr/cm5_os_test/report.hpp"

namespace {

using mcu::host::kMs;
using mcu::host::kUs;

void result(const char* name, double value, const char* unit, const char* limit) {
  std::printf("RESULT %s %.2f %s %s\n", name, value, unit, limit);
}

// vision_fw with the simulated camera on its pins, on the busy field view
// (host/vision/frame_regions.hpp): the cycles PB2 is high in a region frame
// (READ Line and region growing) and, in vision_grid_bench, in a grid frame
// (the test pattern).
void vision() {
  host::vision::SimavrVisionRun run =
      host::vision::run_vision_simavr(host::vision::vision_fw_elf(), host::vision::busy_field_frame(1).stream, 3);
  const host::vision::SimavrRegionFrame& f = run.frames.back();
  result("vision_fw.regions_cycles_per_frame", static_cast<double>(f.busy_cycles), "cycles", "533000");
  result("vision_fw.regions_longest_line_cycles", static_cast<double>(f.worst_line_cycles), "cycles", "null");
  // The grid: the bench image with region and grid frames in turn (no RAM
  // for it beside the bus slave in vision_fw: docs/vision_fw.md).
  host::vision::SimavrVisionRun grid =
      host::vision::run_vision_simavr(host::vision::vision_grid_bench_elf(), host::vision::busy_field_frame(1).stream, 2);
  result("vision_fw.grid_cycles_per_frame", static_cast<double>(grid.frames.back().grid_cycles), "cycles", "533000");
  result("vision_fw.late_lines", run.late_lines, "lines", "0");
  // Edge clustering: the ATmega128 test image (no flash for it in the
  // module yet), lines slow enough for its C (some 64,000 cycles a line).
  host::simavr::CameraTiming slow;
  slow.line_cycles = 100000;
  auto edges = host::vision::run_edges_simavr(host::vision::busy_field_frame(1).stream, 2, slow);
  result("vision_fw.edges_cycles_per_frame", static_cast<double>(edges.back().busy_cycles), "cycles", "533000");
  // The edges image: a frame of segments over the bus, a band of lines a camera frame.
  host::vision::SimavrEdgesRun busy_edges = host::vision::run_edges_simavr_bus(host::vision::busy_field_frame(1).stream);
  result("vision_fw_edges.cycles_per_frame", static_cast<double>(busy_edges.busy_cycles), "cycles", "533000");
  result("vision_fw_edges.camera_frames_per_frame", static_cast<double>(busy_edges.camera_frames), "frames", "null");
  result("vision_fw_edges.longest_line_cycles", static_cast<double>(busy_edges.worst_line_cycles), "cycles", "null");
  result("vision_fw_edges.ram_margin_bytes", busy_edges.stack_margin, "bytes", "null");
  host::world::CameraScene scene;
  scene.ball[2] = scene.geometry.ball_diameter / 2;
  const auto pose = host::world::camera_looking(-1.0, 0, 0.57, 0, 20 * 3.14159265358979323846 / 180);
  host::vision::SimavrEdgesRun default_edges = host::vision::run_edges_simavr_bus(
      host::world::render(host::world::pinhole_camera(), pose, scene, host::world::CameraNoise{}).stream);
  result("vision_fw_edges.default_view_cycles_per_frame", static_cast<double>(default_edges.busy_cycles), "cycles", "533000");
  result("vision_fw_edges.default_view_camera_frames", static_cast<double>(default_edges.camera_frames), "frames", "null");
  result("vision_fw.stack_bytes", run.stack_high_water, "bytes", "null");
  result("vision_fw.ram_margin_bytes", run.stack_margin, "bytes", "null");

  // The built-in table uploaded again, as lut_tool upload does it.
  mcu::host::Scheduler scheduler;
  host::Bus bus(scheduler);
  host::BusMaster port(scheduler, bus);
  host::Master master(port);
  host::simavr::AvrChip chip(scheduler, host::vision::vision_fw_elf(), "vision");
  host::simavr::CameraPart camera(chip, host::simavr::CameraTiming());
  camera.set_frame(host::vision::busy_field_frame(1).stream);
  chip.attach(bus);
  chip.power_on();
  master.timeout_us = 2000;
  master.retries = 80;
  scheduler.run_until(scheduler.now() + 5 * kMs);
  const mcu::host::Time start = scheduler.now();
  host::vision::LutUploadResult up = host::vision::upload_lut(master, 200, vision_fw::kDefaultFlashLut);
  if (!up.error.empty()) throw std::runtime_error("vision_fw: LUT upload: " + up.error);
  result("vision_fw.lut_upload_ms", static_cast<double>(scheduler.now() - start) / kMs, "ms", "null");
}

// One power-on of the scheduler's test image in `scenario`, 55 ms; its value[].
struct Cm5Run {
  uint16_t values[kValueCount];
};

Cm5Run cm5_run(Cm5Scenario scenario) {
  std::string elf = host::simavr::avr_image_dir() + "/cm5_os_test.elf";
  auto symbols = host::simavr::data_symbols(elf);
  if (!symbols.count("cm5_test")) throw std::runtime_error("cm5_os: no cm5_test in " + elf);
  mcu::host::Scheduler scheduler;
  host::simavr::AvrChip chip(scheduler, elf, "cm5");
  chip.power_on();
  for (uint8_t bit = 0; bit < 8; ++bit) chip.set_input_pin('A', bit, (scenario >> bit) & 1);
  scheduler.run_until(scheduler.now() + 55 * kMs);
  uint16_t base = symbols.at("cm5_test");
  if (!chip.data(static_cast<uint16_t>(base + offsetof(Cm5TestReport, done))))
    throw std::runtime_error("cm5_os: a scenario did not finish");
  Cm5Run run;
  for (int v = 0; v < kValueCount; ++v) {
    uint16_t a = static_cast<uint16_t>(base + offsetof(Cm5TestReport, value) + 2 * v);
    run.values[v] = static_cast<uint16_t>(chip.data(a) | chip.data(static_cast<uint16_t>(a + 1)) << 8);
  }
  return run;
}

void cm5_os() {
  Cm5Run switches = cm5_run(kScenarioSwitchCycles);
  result("cm5_os.context_switch_cycles", switches.values[kYieldMinCycles], "cycles", "120");
  result("cm5_os.preempt_switch_cycles", switches.values[kPreemptMinCycles], "cycles", "null");
  Cm5Run irq = cm5_run(kScenarioIrqLatency);
  result("cm5_os.irq_off_max_cycles", irq.values[kIrqLatencyMaxCycles], "cycles", "320");
  uint16_t table = host::simavr::data_symbol_size(host::simavr::avr_image_dir() + "/cm5_os.elf", "mcu::port::Instance<os::kernel::ThreadTable>::object");
  if (table == 0) throw std::runtime_error("cm5_os: no thread table (os::kernel::ThreadTable)");
  result("cm5_os.ram_per_thread_bytes", table / os::kMaxThreads + os::kMinStackBytes, "bytes", "null");

  host::Cm5Rig rig(host::Cm5Rig::Backend::kSimavr);
  rig.run_for(3 * mcu::host::kS);
  if (rig.sync_starts.size() < 250) throw std::runtime_error("cm5_os: too few control cycles on the bus");
  Cm5Report r = rig.report();
  result("cm5_os.control_jitter_us", rig.jitter_us(), "us", "100");
  result("cm5_os.bus_reads_per_s", (r.reads_ok + r.io_reads_ok) / 3.0, "1/s", "null");
  for (int t = 0; t < 4; ++t) {
    char name[48];
    std::snprintf(name, sizeof name, "cm5_os.stack_used_thread%d_bytes", t);
    result(name, r.stack_used[t], "bytes", "null");
  }
}

}  // namespace

int main() {
  try {
    vision();
    cm5_os();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_avr_parts: %s\n", e.what());
    return 1;
  }
  return 0;
}
