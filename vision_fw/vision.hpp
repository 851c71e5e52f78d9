// vision_fw: the colour vision module (thesis chapter 10): the on-line
// colour algorithms and the camera interface (10.1, camera.hpp); the bus
// slave and the LUT bootloader (10.2) come next (docs/vision_fw.md). Until
// then the firmware runs a region frame on the camera and a grid frame on a
// test pattern in turn.
#pragma once
#include <stdint.h>
#include "grid.hpp"
#include "image_format.hpp"
#include "regions.hpp"

namespace vision_fw {

enum Algorithm : uint8_t { kRegions = 0, kGrid = 1 };

// The algorithms run one at a time (selected by command, issue 4), so their
// buffers share RAM.
struct RegionsWork {
  uint8_t line[kImageWidth];  // one line of colour classes
  RegionState regions;
};
constexpr uint8_t kGridChunk = 20;  // the grid takes a line in pieces of four cells
struct GridWork {
  uint8_t chunk[kGridChunk];
  GridState grid;
};
union Work {
  RegionsWork regions;
  GridWork grid;
};

// Everything the firmware remembers (mcu::instance).
struct State {
  Work work;
  uint8_t algorithm;
  uint8_t late_lines;  // camera lines lost since reset (saturates at 255)
  uint8_t frame_counter;
  uint8_t result_count;  // regions of the last region frame
};

// The test pattern's colour class at (x, y): a green field, a white line
// and an orange ball, classified through the built-in LUT.
uint8_t test_pattern_class(uint8_t x, uint8_t y);

struct App {
  static void init();
  static void poll();
  static void on_uart_receive(uint8_t byte);
};

}  // namespace vision_fw
