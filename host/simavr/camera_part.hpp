// The vision module's camera as a simavr part (thesis 10.1): it drives the
// AVR's PIND in step with the MCU's clock, from a simulated camera's nibble
// stream (host/world/camera.hpp; the same stream the host build reads,
// vision_fw/host/camera_feed.hpp). Pins (vision_fw/boards/camera/board.hpp):
// PD4..PD7 the byte's 4 MSBs, PD3 HREF, PD2 VSYNC.
//
// The camera is clocked from the MCU's crystal, so its signals are a
// function of the cycle count: the part answers the AVR's reads of PIND
// with that function (an I/O read hook, like AvrChip's USART), exact to the
// cycle and with no event a byte. PD0 and PD1 (the USART) read as simavr has
// them.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "host/simavr/avr_chip.hpp"

namespace host {
namespace simavr {

// One frame: `lines_per_frame` line periods of `line_cycles`; VSYNC high for
// the first `vsync_lines`, the 120 active lines from `first_active_line`,
// each with HREF high for 320 bytes of `cycles_per_byte` at its start, and
// byte k on the port during [k, k + 1) * cycles_per_byte after HREF rose.
// The defaults: a 2 MHz pixel clock (16 MHz / 8, READ Line's floor) and a
// 14,000-cycle line (1.14 kHz), 140 lines: 1,960,000 cycles = 8.2 frames/s.
// READ Line and a line's region growing take up to some 9,300 cycles on a
// busy view, and with one line buffer the next line must not start before
// they are done (docs/vision_fw.md); 6,000-cycle lines would be the
// thesis's 19 frames/s.
struct CameraTiming {
  uint32_t cycles_per_byte = 8;
  uint32_t line_cycles = 14000;
  uint32_t lines_per_frame = 140;
  uint32_t vsync_lines = 3;
  uint32_t first_active_line = 10;
  // The data's lag behind HREF (cycles; negative: ahead): byte k on the port
  // during [k, k + 1) * cycles_per_byte + data_delay_cycles, to test READ
  // Line's margins (a real camera's data and HREF change on the same clock).
  int32_t data_delay_cycles = 0;
  uint32_t frame_cycles() const { return line_cycles * lines_per_frame; }
};

constexpr int kStreamBytesPerLine = 320;
constexpr int kStreamLines = 120;

class CameraPart {
 public:
  // Hooks the chip's PIND; throws std::invalid_argument on a timing whose
  // lines do not fit (HREF longer than a line, active lines past the frame).
  explicit CameraPart(AvrChip& chip, CameraTiming timing = {});
  ~CameraPart();
  CameraPart(const CameraPart&) = delete;
  CameraPart& operator=(const CameraPart&) = delete;

  // The stream every frame from the next VSYNC on: 120 x 320 nibbles (0..15)
  // in the sensor's order; throws std::invalid_argument on another size.
  void set_frame(const std::vector<uint8_t>& stream);
  // Applied to each frame's stream as it is latched at VSYNC: the camera's
  // registers acting on the image (CameraRegisters::apply). Empty: none.
  void set_frame_filter(std::function<void(std::vector<uint8_t>&)> filter) { filter_ = std::move(filter); }
  const CameraTiming& timing() const { return timing_; }
  // The cycle (since the chip's reset) at which frame `n`'s VSYNC rises.
  uint64_t frame_start_cycle(uint64_t n) const { return n * timing_.frame_cycles(); }
  // PIND's camera bits (PD2..PD7) at a cycle.
  uint8_t port_bits(uint64_t cycle);

 private:
  static uint8_t read_pind(avr_t* avr, uint16_t addr, void* param);
  AvrChip& chip_;
  CameraTiming timing_;
  std::vector<uint8_t> pending_, current_;
  std::function<void(std::vector<uint8_t>&)> filter_;
  uint64_t current_frame_ = UINT64_MAX;
  void* saved_read_ = nullptr;  // simavr's own PIND handler
  void* saved_param_ = nullptr;
};

}  // namespace simavr
}  // namespace host
