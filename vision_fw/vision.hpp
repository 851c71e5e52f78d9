// vision_fw: the colour vision module (thesis chapter 10) as a slave on the
// servo bus: region growing on the camera (frames.hpp) and the control
// table (control_table.def) that sets it and shows its results. The grid
// and the edge clustering are not in this image (RAM and flash:
// docs/vision_fw.md); tests/avr/vision_grid_bench runs the grid.
#pragma once
#include <stdint.h>
#include "control_table.hpp"
#include "frames.hpp"
#include "lut_upload.hpp"
#include "mcu/dxl/slave.hpp"

namespace vision_fw {

// The frame's memory (mcu::instance). The settings and the frame's figures
// (frame_counter, result_count, late_lines) are the slave's registers, an
// instance of its own.
struct State {
  RegionsWork regions;
  LutUpload lut;
};
using Slave = dxl::Slave<ControlTable>;

struct App {
  static void init();
  static void poll();
  static void on_uart_receive(uint8_t byte);
};

}  // namespace vision_fw
