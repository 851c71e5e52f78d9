// The real vision_fw image in simavr with the simulated camera on its pins
// (host/simavr/camera_part.hpp), run for a few frames and read back from
// the chip: the region frames' results as the firmware had them when its
// frame ended, and what they cost. For the simavr tests, `make bench` and
// `vision_run --backend simavr`.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "host/simavr/camera_part.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/edges.hpp"
#include "vision_fw/regions.hpp"

namespace host {
namespace vision {

struct SimavrRegionFrame {
  std::vector<vision_fw::RegionResult> results;  // unordered, as on the chip
  uint64_t busy_cycles = 0;        // PB2 high from the frame's start to its end (PB1 rising)
  uint64_t worst_line_cycles = 0;  // the longest stretch of PB2 high within it (READ Line and a line's growing)
  uint64_t grid_cycles = 0;        // PB2 high in the grid frame (test pattern) before it; 0 for the first
                                   // (vision_grid_bench; vision_fw's grid: run_grid_simavr_bus)
};

struct SimavrVisionRun {
  std::vector<SimavrRegionFrame> frames;
  uint8_t late_lines = 0;  // State::late_lines at the end
  uint16_t static_ram = 0, stack_high_water = 0;
  int stack_margin = 0;
};

// Runs `elf` with `stream` (120 x 320 nibbles) on the camera until `frames`
// region frames ended (or 5 s of simulated time); throws std::runtime_error
// when the image has no vision_fw::State or never ends a frame.
SimavrVisionRun run_vision_simavr(const std::string& elf, const std::vector<uint8_t>& stream, int frames,
                                  const simavr::CameraTiming& timing = {});

// The default image: $FUMANOID_AVR_DIR or build/avr, vision_fw.elf (the
// module on the bus: region frames at reset, the grid by its register).
std::string vision_fw_elf();
// vision_grid_bench.elf: region and grid frames in turn, no bus
// (tests/avr/vision_grid_bench).
std::string vision_grid_bench_elf();

// vision_fw.elf on a virtual bus with the camera on its pins: a master
// writes grid_threshold and algorithm = grid, then reads the two halves of
// the grid over the bus (host/vision/bus_grid.hpp), each as soon as its
// frame ended. `cells` 24 x 32 (rows 0-11 from one camera frame, 12-23
// from the next); each half frame's PB2-high cycles, its longest line.
struct SimavrGridRun {
  std::vector<uint8_t> cells;
  uint64_t top_cycles = 0, bottom_cycles = 0;  // the frames of rows 0-11 and 12-23
  uint64_t worst_line_cycles = 0;
  uint8_t late_lines = 0;
  uint16_t static_ram = 0, stack_high_water = 0;
  int stack_margin = 0;
};
SimavrGridRun run_grid_simavr_bus(const std::vector<uint8_t>& stream, uint8_t threshold,
                                  const simavr::CameraTiming& timing = {});

// vision_fw_edges.elf (the module's edges image: docs/vision_fw.md "The
// edges on the bus") on a virtual bus with the camera on its pins: a master
// writes return_delay_time 0 and the settings, then reads the segments of
// the first frame of segments that began after them over the bus
// (host/vision/bus_edges.hpp), as soon as it ended (PB1). The frame of
// segments' PB2-high cycles (all its bands, from the last frame's end to
// its own), the camera frames it spanned, its longest PB2-high stretch.
std::string vision_fw_edges_elf();
// The camera as the edges image sets it (CLKRC 3: vision_fw/camera.hpp
// kRawCyclesPerByte): a byte every 16 cycles, and every line and frame
// twice as long as CameraTiming's defaults (28,000-cycle lines, 140 a
// frame: 3.92 M cycles, 4.1 frames/s).
simavr::CameraTiming edges_camera_timing();
struct SimavrEdgesRun {
  std::vector<vision_fw::EdgeResult> segments;  // as the window gave them (unordered)
  uint8_t result_count = 0;                     // the register, as read
  uint8_t frame = 0;                            // frame_counter of those segments
  uint64_t busy_cycles = 0;
  uint64_t camera_frames = 0;
  uint64_t worst_line_cycles = 0;
  uint8_t late_lines = 0;  // the register after the read: each band that ended early counted one
  uint16_t static_ram = 0, stack_high_water = 0;
  int stack_margin = 0;
};
SimavrEdgesRun run_edges_simavr_bus(const std::vector<uint8_t>& stream, uint8_t threshold = vision_fw::EdgesImage::kThreshold,
                                    uint8_t min_pixels = 4, const simavr::CameraTiming& timing = edges_camera_timing());

// The edge clustering test image (tests/avr/vision_edges_bench, an
// ATmega128 with the raw 320-byte line: the C's cycles without the
// module's bands) on the camera's stream: each frame's segments and its
// PB2-high cycles.
struct SimavrEdgeFrame {
  std::vector<vision_fw::EdgeResult> segments;
  uint64_t busy_cycles = 0;
  uint64_t worst_line_cycles = 0;
};
std::vector<SimavrEdgeFrame> run_edges_simavr(const std::vector<uint8_t>& stream, int frames,
                                              const simavr::CameraTiming& timing = {});

}  // namespace vision
}  // namespace host
