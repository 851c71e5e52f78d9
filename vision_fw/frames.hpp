// The frames of the vision module's algorithms (thesis 10.2), line by line
// with no frame buffer: a region frame from the camera, and a grid frame
// on the built-in test pattern (the grid's 869 B and a camera line do not
// fit in 1 KB together; docs/vision_fw.md). vision.cpp (the module on the
// bus) and tests/avr/vision_grid_bench (the grid's cycles) run them.
#pragma once
#include <stdint.h>
#include "grid.hpp"
#include "image_format.hpp"
#include "regions.hpp"

namespace vision_fw {

// The algorithms run one at a time, so their buffers can share RAM.
struct RegionsWork {
  uint8_t line[kImageWidth];  // one line of colour classes
  RegionState regions;
};
constexpr uint8_t kGridChunk = 20;  // the grid takes a line in pieces of four cells
struct GridWork {
  uint8_t chunk[kGridChunk];
  GridState grid;
};

// Called after camera line `y` is read, interrupts still off (the bus
// slave checks what the USART lost meanwhile), and with kFrameStart once
// the frame has started, before the last one's results are cleared; may
// be null.
constexpr uint8_t kFrameStart = 0xFF;
using LineRead = void (*)(uint8_t y);

// Waits for the frame (VSYNC), then grows the regions of its 120 lines. A
// line that came before the last one was done is lost and counted in
// `late_lines` (saturating); the next one takes its place.
void run_regions_frame(RegionsWork& w, uint8_t min_pixels, uint8_t& late_lines, LineRead line_read);

// A grid frame of the test pattern with `threshold` pixels a cell.
void run_grid_frame(GridWork& w, uint8_t threshold);

// The test pattern's colour class at (x, y): a green field, a white line
// and an orange ball, classified through the module's LUT.
uint8_t test_pattern_class(uint8_t x, uint8_t y);

}  // namespace vision_fw
