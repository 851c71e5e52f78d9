// vision_fw: the colour vision module (thesis chapter 10) as a slave on the
// servo bus: region growing or the grid on the camera (frames.hpp, the
// `algorithm` register) and the control table (control_table.def) that
// sets them and shows their results; built with VISION_FW_EDGES
// (variant.hpp), the edge clustering instead (vision_fw_edges: the one
// image has no flash for it, docs/vision_fw.md "The edges on the bus").
#pragma once
#include <stdint.h>
#include "control_table.hpp"
#include "frames.hpp"
#include "lut_upload.hpp"
#include "mcu/dxl/eeprom_image.hpp"
#include "mcu/dxl/slave.hpp"

namespace vision_fw {

// The frame's memory (mcu::instance). The settings and the frame's figures
// (frame_counter, result_count, late_lines) are the slave's registers, an
// instance of its own.
// The algorithms' frames share their RAM (docs/vision_fw.md "RAM and
// flash"): `running` says whose the union's bytes are; a switch of the
// `algorithm` register takes effect at the next frame's start and starts
// over (the grid with its top half).
struct State {
  FrameWork work;
  LutUpload lut;
  dxl::EepromImage<ControlTable> eeprom;  // the EEPROM area, saved between frames
  uint8_t running;     // the algorithm of the frame in `work`
#if VISION_FW_EDGES
  EdgeBand band;       // where the frame of segments is (frames.hpp)
#else
  bool grid_bottom;    // the grid's next frame grids rows 12-23
#endif
};
using Slave = dxl::Slave<ControlTable>;

struct App {
  static void init();
  static void poll();
  static void on_uart_receive(uint8_t byte);
  static bool on_uart_idle();  // the AVR's receive path, nothing queued (mcu/avr/firmware_port.hpp)
};

}  // namespace vision_fw
