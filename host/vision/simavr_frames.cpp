#include "host/vision/simavr_frames.hpp"

#include <stdexcept>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/pin_meter.hpp"
#include "host/simavr/probe.hpp"
#include "host/vision/bus_edges.hpp"
#include "host/vision/bus_grid.hpp"
#include "vision_fw/camera.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/grid.hpp"

namespace host {
namespace vision {
namespace {

// vision_fw::State on the AVR (no padding): RegionsWork first (in the
// grid bench image, a union with the grid's work, then algorithm,
// late_lines, frame_counter, result_count; in vision_fw the counters are
// the slave's registers, its regs_ first in dxl::Slave); the region results
// in RegionsWork after the 160-byte line and the RegionState fields before
// them (regions.hpp: runs 4 B, two counts, previous, line, regions 15 B,
// free head, free count). A wrong offset reads results that do not match
// the host build's, which the simavr tests compare.
constexpr uint16_t kAvrRegionStateResults = 2 * vision_fw::kMaxRunsPerLine * 4 + 4 + vision_fw::kMaxRegions * 15 + 2;
constexpr uint16_t kAvrResultsOffset = vision_fw::kImageWidth + kAvrRegionStateResults;
constexpr uint16_t kAvrResultBytes = 9;

constexpr const char* kSlaveSymbol = "_ZN3mcu4port8InstanceIN3dxl5SlaveIN9vision_fw12ControlTableEEEE6objectE";

struct StateView {
  const simavr::AvrChip& chip;
  uint16_t base, size;
  int registers;  // the slave's regs_, -1 in an image without it
  uint8_t byte(uint16_t offset) const { return chip.data(static_cast<uint16_t>(base + offset)); }
  uint8_t counter(uint8_t address, uint16_t tail_offset) const {
    return registers >= 0 ? chip.data(static_cast<uint16_t>(registers + address))
                          : byte(static_cast<uint16_t>(size - tail_offset));
  }
  uint8_t result_count() const { return counter(vision_fw::reg::result_count, 1); }
  uint8_t late_lines() const { return counter(vision_fw::reg::late_lines, 3); }
  std::vector<vision_fw::RegionResult> results() const {
    std::vector<vision_fw::RegionResult> out;
    for (uint16_t i = 0; i < result_count() && i < vision_fw::kMaxResults; ++i) {
      uint16_t o = static_cast<uint16_t>(kAvrResultsOffset + i * kAvrResultBytes);
      vision_fw::RegionResult r;
      r.object = byte(o);
      r.pixels = static_cast<uint16_t>(byte(o + 1) | byte(o + 2) << 8);
      r.centroid_x = byte(o + 3), r.centroid_y = byte(o + 4);
      r.x_min = byte(o + 5), r.x_max = byte(o + 6), r.y_min = byte(o + 7), r.y_max = byte(o + 8);
      out.push_back(r);
    }
    return out;
  }
};

uint64_t longest_high(const std::vector<simavr::PinEdge>& edges, uint64_t from, uint64_t to) {
  uint64_t longest = 0;
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    if (!edges[i].level || edges[i].cycle < from || edges[i + 1].cycle > to) continue;
    longest = std::max(longest, edges[i + 1].cycle - edges[i].cycle);
  }
  return longest;
}

// The module's image on a virtual bus with its camera, a master at id 200
// (the run_*_simavr_bus runs), powered on and 5 ms past its start-up; the
// module answers between camera lines, so the master retries over more
// than a frame.
struct ModuleOnBus {
  static constexpr uint8_t kId = 200;
  std::string elf;
  mcu::host::Scheduler scheduler;
  host::Bus bus{scheduler};
  host::BusMaster port{scheduler, bus};
  host::Master master{port};
  simavr::AvrChip chip;
  simavr::CameraPart camera;
  simavr::PinMeter busy{chip, 'B', 2};  // PB2 high while working
  simavr::PinMeter done{chip, 'B', 1};  // PB1 high at a frame's end

  ModuleOnBus(const std::string& image, const char* name, const std::vector<uint8_t>& stream,
              const simavr::CameraTiming& timing)
      : elf(image), chip(scheduler, image, name), camera(chip, timing) {
    camera.set_frame(stream);
    chip.attach(bus);
    chip.power_on();
    master.timeout_us = 2000;
    master.retries = 80;
    run_for(5 * mcu::host::kMs);
  }
  ~ModuleOnBus() { done.on_edge = nullptr; }
  void run_for(mcu::host::Time t) { scheduler.run_until(scheduler.now() + t); }
  uint8_t read_byte(uint8_t address) {
    uint8_t v = 0;
    if (master.read(kId, address, 1, &v) != dxl::Result::kOk) throw std::runtime_error(elf + ": no answer");
    return v;
  }

  // A frame's end (PB1 rising): PB2's high cycles since the end before,
  // its longest stretch, the camera frames between the two ends.
  struct FrameEnd {
    uint64_t cycles = 0, worst_line = 0, camera_frames = 0;
  };
  // From here on, each frame's end is counted and its figures kept.
  void watch_frame_ends() {
    done.on_edge = [this](const simavr::PinEdge& e) {
      if (!e.level) return;
      const uint64_t frame = camera.timing().frame_cycles();
      last_end_.cycles = busy.high_cycles(frame_start_, e.cycle);
      last_end_.worst_line = longest_high(busy.edges(), frame_start_, e.cycle);
      last_end_.camera_frames = (e.cycle - frame_start_ + frame / 2) / frame;
      frame_start_ = e.cycle;
      ++ends_;
    };
  }
  // Runs until the next frame's end (false at `limit`, before one) and
  // gives its figures as they were then; no polling meanwhile (the frame's
  // cycles are the idle bus's), so the master reads as soon as it ended.
  bool next_frame_end(mcu::host::Time limit, FrameEnd& end) {
    const int ended = ends_;
    while (ends_ == ended && scheduler.now() < limit) run_for(100 * mcu::host::kUs);
    end = last_end_;
    return ends_ != ended;
  }
  void stop_watching() { done.on_edge = nullptr; }
  // A run's closing figures: late_lines as the module reads it, the
  // chip's static RAM and stack.
  template <class Run>
  void closing_figures(Run& run) {
    run.late_lines = read_byte(vision_fw::reg::late_lines);
    run.static_ram = chip.static_ram();
    run.stack_high_water = chip.stack_high_water();
    run.stack_margin = chip.stack_margin();
  }

 private:
  FrameEnd last_end_;
  uint64_t frame_start_ = 0;
  int ends_ = 0;
};

}  // namespace

std::string vision_fw_elf() { return simavr::avr_image_dir() + "/vision_fw.elf"; }
std::string vision_grid_bench_elf() { return simavr::avr_image_dir() + "/vision_grid_bench.elf"; }

SimavrVisionRun run_vision_simavr(const std::string& elf, const std::vector<uint8_t>& stream, int frames,
                                  const simavr::CameraTiming& timing) {
  auto symbols = simavr::data_symbols(elf);
  const char* name = "_ZN3mcu4port8InstanceIN9vision_fw5StateEE6objectE";
  uint16_t size = simavr::data_symbol_size(elf, "mcu::port::Instance<vision_fw::State>::object");
  if (!symbols.count(name) || size < 4) throw std::runtime_error(elf + ": no vision_fw::State (not a vision_fw image?)");
  mcu::host::Scheduler scheduler;
  simavr::AvrChip chip(scheduler, elf, "vision");
  StateView state{chip, symbols.at(name), size, symbols.count(kSlaveSymbol) ? symbols.at(kSlaveSymbol) : -1};
  simavr::CameraPart camera(chip, timing);
  camera.set_frame(stream);
  simavr::PinMeter busy(chip, 'B', 2);
  simavr::PinMeter done(chip, 'B', 1);
  SimavrVisionRun run;
  uint64_t frame_start = 0, grid_cycles = 0;
  done.on_edge = [&](const simavr::PinEdge& e) {
    if (e.level) {
      SimavrRegionFrame f;
      f.results = state.results();
      f.busy_cycles = busy.high_cycles(frame_start, e.cycle);
      f.worst_line_cycles = longest_high(busy.edges(), frame_start, e.cycle);
      f.grid_cycles = grid_cycles;
      run.frames.push_back(f);
    } else {
      grid_cycles = busy.high_cycles(frame_start, e.cycle);
    }
    frame_start = e.cycle;
  };
  chip.power_on();
  const mcu::host::Time limit = scheduler.now() + 5 * mcu::host::kS;
  while (static_cast<int>(run.frames.size()) < frames && scheduler.now() < limit)
    scheduler.run_until(scheduler.now() + mcu::host::kMs);
  done.on_edge = nullptr;
  if (static_cast<int>(run.frames.size()) < frames)
    throw std::runtime_error(elf + ": " + std::to_string(run.frames.size()) + " of " + std::to_string(frames) +
                             " region frames in 5 s");
  run.late_lines = state.late_lines();
  run.static_ram = chip.static_ram();
  run.stack_high_water = chip.stack_high_water();
  run.stack_margin = chip.stack_margin();
  return run;
}

SimavrGridRun run_grid_simavr_bus(const std::vector<uint8_t>& stream, uint8_t threshold,
                                  const simavr::CameraTiming& timing) {
  ModuleOnBus m(vision_fw_elf(), "vision", stream, timing);
  constexpr uint8_t kId = ModuleOnBus::kId;
  // Return delay 0: rows 12-23 are read in the blanking after their frame.
  if (m.master.write_byte(kId, vision_fw::reg::return_delay_time, 0) != dxl::Result::kOk ||
      m.master.write_byte(kId, vision_fw::reg::grid_threshold, threshold) != dxl::Result::kOk ||
      m.master.last_error() != 0 ||
      m.master.write_byte(kId, vision_fw::reg::algorithm, vision_fw::kGrid) != dxl::Result::kOk ||
      m.master.last_error() != 0)
    throw std::runtime_error(m.elf + ": the module did not take grid_threshold and algorithm");
  SimavrGridRun run;
  run.cells.assign(vision_fw::kGridRows * vision_fw::kGridColumns, 0);
  bool have[2] = {false, false};
  m.watch_frame_ends();
  const mcu::host::Time limit = m.scheduler.now() + 5 * mcu::host::kS;
  ModuleOnBus::FrameEnd end;
  while (!(have[0] && have[1]) && m.next_frame_end(limit, end)) {
    BusGridHalf half = read_bus_grid_half(m.master, kId);
    if (half.result != dxl::Result::kOk || half.torn) continue;
    std::copy(half.cells.begin(), half.cells.end(), run.cells.begin() + half.first_row * vision_fw::kGridColumns);
    have[half.first_row != 0] = true;
    (half.first_row ? run.bottom_cycles : run.top_cycles) = end.cycles;
    run.worst_line_cycles = std::max(run.worst_line_cycles, end.worst_line);
  }
  m.stop_watching();
  if (!(have[0] && have[1])) throw std::runtime_error(m.elf + ": no whole grid read over the bus in 5 s");
  m.closing_figures(run);
  return run;
}

std::string vision_fw_edges_elf() { return simavr::avr_image_dir() + "/vision_fw_edges.elf"; }

simavr::CameraTiming edges_camera_timing() {
  simavr::CameraTiming t;
  t.cycles_per_byte = vision_fw::camera::kRawCyclesPerByte;
  t.line_cycles = t.line_cycles * vision_fw::camera::kRawCyclesPerByte / vision_fw::camera::kCyclesPerByte;
  return t;
}

SimavrEdgesRun run_edges_simavr_bus(const std::vector<uint8_t>& stream, uint8_t threshold, uint8_t min_pixels,
                                    const simavr::CameraTiming& timing) {
  ModuleOnBus m(vision_fw_edges_elf(), "vision_edges", stream, timing);
  constexpr uint8_t kId = ModuleOnBus::kId;
  // Return delay 0: the segments are read in the blanking after their frame.
  if (m.master.write_byte(kId, vision_fw::reg::return_delay_time, 0) != dxl::Result::kOk ||
      m.master.write_byte(kId, vision_fw::reg::edge_threshold, threshold) != dxl::Result::kOk ||
      m.master.last_error() != 0 ||
      m.master.write_byte(kId, vision_fw::reg::min_pixels, min_pixels) != dxl::Result::kOk ||
      m.master.last_error() != 0)
    throw std::runtime_error(m.elf + ": the module did not take its settings");
  if (m.read_byte(vision_fw::reg::algorithm) != vision_fw::kEdges) throw std::runtime_error(m.elf + ": not the edges image");
  // The settings count from the next frame of segments (the one under way
  // may have begun before them), whose cycles run from that one's end.
  const uint8_t written = m.read_byte(vision_fw::reg::frame_counter);
  const uint8_t first_frame = static_cast<uint8_t>(written + 2);
  SimavrEdgesRun run;
  bool have = false;
  m.watch_frame_ends();
  const mcu::host::Time limit = m.scheduler.now() + 120 * mcu::host::kS;
  ModuleOnBus::FrameEnd end;
  while (!have && m.next_frame_end(limit, end)) {
    BusSegments got = read_bus_segments(m.master, kId);
    if (got.result != dxl::Result::kOk || got.torn || static_cast<uint8_t>(got.frame - first_frame) >= 0x80) continue;
    run.segments = got.segments;
    run.result_count = got.count;
    run.frame = got.frame;
    run.busy_cycles = end.cycles;
    run.worst_line_cycles = end.worst_line;
    run.camera_frames = end.camera_frames;
    have = true;
  }
  m.stop_watching();
  if (!have) throw std::runtime_error(m.elf + ": no frame of segments read over the bus in 120 s");
  m.closing_figures(run);
  return run;
}

std::vector<SimavrEdgeFrame> run_edges_simavr(const std::vector<uint8_t>& stream, int frames,
                                              const simavr::CameraTiming& timing) {
  const std::string elf = simavr::avr_image_dir() + "/vision_edges_bench.elf";
  auto symbols = simavr::data_symbols(elf);
  if (!symbols.count("edges_report")) throw std::runtime_error(elf + ": no edges_report");
  const uint16_t report = symbols.at("edges_report");
  mcu::host::Scheduler scheduler;
  simavr::AvrChip chip(scheduler, elf, "edges");
  simavr::CameraPart camera(chip, timing);
  camera.set_frame(stream);
  simavr::PinMeter busy(chip, 'B', 2);
  simavr::PinMeter done(chip, 'B', 1);
  std::vector<SimavrEdgeFrame> out;
  uint64_t frame_start = 0;
  done.on_edge = [&](const simavr::PinEdge& e) {
    SimavrEdgeFrame f;
    auto byte = [&](int offset) { return chip.data(static_cast<uint16_t>(report + offset)); };
    for (int i = 0; i < byte(0) && i < vision_fw::kMaxEdgeResults; ++i) {
      int o = 1 + 7 * i;
      vision_fw::EdgeResult r;
      r.x0 = byte(o), r.y0 = byte(o + 1), r.x1 = byte(o + 2), r.y1 = byte(o + 3), r.direction = byte(o + 4);
      r.pixels = static_cast<uint16_t>(byte(o + 5) | byte(o + 6) << 8);
      f.segments.push_back(r);
    }
    f.busy_cycles = busy.high_cycles(frame_start, e.cycle);
    f.worst_line_cycles = longest_high(busy.edges(), frame_start, e.cycle);
    out.push_back(f);
    frame_start = e.cycle;
  };
  chip.power_on();
  const mcu::host::Time limit = scheduler.now() + 5 * mcu::host::kS;
  while (static_cast<int>(out.size()) < frames && scheduler.now() < limit)
    scheduler.run_until(scheduler.now() + mcu::host::kMs);
  done.on_edge = nullptr;
  if (static_cast<int>(out.size()) < frames) throw std::runtime_error(elf + ": no frame in 5 s");
  return out;
}

}  // namespace vision
}  // namespace host
