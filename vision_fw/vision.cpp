#include "vision.hpp"

#include "boards/camera/board.hpp"
#include "camera.hpp"
#include "camera_config.hpp"
#include "mcu/hal/clock.hpp"
#include "mcu/hal/system.hpp"
#include "mcu/hal/uart.hpp"

namespace vision_fw {
namespace {

State& state() { return mcu::instance<State>(); }
Slave& slave() { return mcu::instance<Slave>(); }

// After each camera line, interrupts still off: bus bytes that came while
// it was read and overran the USART cut a packet, which is dropped whole.
// At the frame's start the last one's results go (the window shows the new
// ones as they grow): result_count says so until the frame ends. Inlined
// into the frame loop (a call was 16 cycles a line; inlined, the loop's y
// never equals kFrameStart and its test goes).
__attribute__((always_inline)) inline void check_bus_after_line(uint8_t y) {
  Slave& bus = slave();
  if (y == kFrameStart) bus.set_byte(reg::result_count, kGrowing);
  else if (mcu::uart::take_overrun()) bus.resync();
}

#if !VISION_FW_EDGES
// Byte `at` (0..8) of region `index` in the window: object, pixels (low
// byte first), centroid x, y, x_min, x_max, y_min, y_max; 0 past the last
// region. Byte by byte, with no copy on the stack: it runs in the receive
// interrupt on top of a line's growing (RAM).
uint8_t region_byte(const RegionState& s, uint8_t index, uint8_t at) {
  if (index >= s.result_count || index >= kMaxResults) return 0;
  const RegionResult& r = s.results[index];
  switch (at) {
    case 0: return r.object;
    case 1: return static_cast<uint8_t>(r.pixels);
    case 2: return static_cast<uint8_t>(r.pixels >> 8);
    case 3: return r.centroid_x;
    case 4: return r.centroid_y;
    case 5: return r.x_min;
    case 6: return r.x_max;
    case 7: return r.y_min;
    default: return r.y_max;
  }
}
#endif

}  // namespace

#if VISION_FW_EDGES
// In the receive interrupt, as the slave answers a READ: the last frame of
// segments' from record result_index on, 7 bytes each (EdgeResult's, in
// memory in the window's order), zeros past the last. They are whole from
// the frame of segments' end until the next one starts (result_count
// says: 255 meanwhile).
void ControlTable::read_into(const uint8_t* regs, uint8_t address, uint8_t count, uint8_t* out) {
  static_assert(sizeof(EdgeResult) == kSegmentRecordBytes, "EdgeResult is the window's record, byte for byte");
  uint8_t i = 0;
  for (; i < count && address < reg::results; ++i, ++address) out[i] = regs[address];
  uint8_t index = regs[reg::result_index];
  uint8_t at = static_cast<uint8_t>(address - reg::results);
  const EdgeState& s = state().work.edges;
  for (; at >= kSegmentRecordBytes; at = static_cast<uint8_t>(at - kSegmentRecordBytes)) ++index;
  for (; i < count; ++i) {
    out[i] = index < s.result_count ? reinterpret_cast<const uint8_t*>(&s.results[index])[at] : 0;
    if (++at == kSegmentRecordBytes) {
      at = 0;
      ++index;
    }
  }
}
#else
// In the receive interrupt, as the slave answers a READ. The window shows
// the last frame's results until the next frame starts (through the
// vertical blanking); frame_counter says which frame they are. The grid's:
// row result_index when it is one of the rows result_count - 12 ..
// result_count - 1 the last grid frame made (12: rows 0-11, 24: rows
// 12-23; 255 while a frame grows: none), else zeros.
void ControlTable::read_into(const uint8_t* regs, uint8_t address, uint8_t count, uint8_t* out) {
  uint8_t i = 0;
  for (; i < count && address < reg::results; ++i, ++address) out[i] = regs[address];
  uint8_t index = regs[reg::result_index];
  uint8_t at = static_cast<uint8_t>(address - reg::results);
  const State& s = state();
  if (s.running == kGrid) {
    uint8_t row = static_cast<uint8_t>(index - (regs[reg::result_count] - kGridHalfRows));
    if (i < count && row < kGridHalfRows)  // i == count: a READ below the window
      for (const uint8_t* cell = &s.work.grid.grid.cells[row][at]; i < count; ++i) out[i] = *cell++;
    for (; i < count; ++i) out[i] = 0;
    return;
  }
  for (; at >= kRegionRecordBytes; at = static_cast<uint8_t>(at - kRegionRecordBytes)) ++index;
  for (; i < count; ++i) {
    out[i] = region_byte(s.work.regions.regions, index, at);
    if (++at == kRegionRecordBytes) {
      at = 0;
      ++index;
    }
  }
}
#endif

// Every rule is a register's range (algorithm's too: 0..1 in this image,
// 2..2 in the edges image, docs/vision_fw.md), but the LUT upload's,
// whose writes go into flash here, before the answer (lut_upload.hpp). A
// WRITE taken that covers the camera's registers is a request for the
// main loop (camera_config.hpp).
uint8_t ControlTable::check_write(const uint8_t*, uint8_t address, const uint8_t* data, uint8_t count) {
  uint8_t* regs = slave().registers();
  uint8_t errors = 0;
  if (address >= reg::lut_page && address <= reg::lut_checksum) errors = lut_write(state().lut, regs, address, data, count);
  if (!(errors & dxl::kRangeError)) camera_request(regs, address, count);
  return errors;
}

void App::init() {
  Slave& bus = slave();
  bus.init();
  lut_init(bus.registers());
  camera_init(bus.registers());  // the start-up table over TWI, interrupts still off
  mcu::clock::init();  // the parser's inter-byte timeout
  mcu::uart::init(bus.byte(reg::baud_rate));
  board::FrameDone::clear();
  board::FrameDone::output();
  board::Busy::set();
  board::Busy::output();
  mcu::wake();
}

// One frame of the algorithm. The bus is heard all along but for the line reads
// (docs/vision_fw.md: the bus and the camera). From the frame's start the
// last one's results are gone (check_bus_after_line). The test point PB1
// is high from a frame's end to the next one's poll, so simavr can time it.
// No frames without a valid LUT: during an upload, after a cut one.
void App::poll() {
  State& s = state();
  Slave& bus = slave();
  bus.service();  // a new baud rate, once the answer that set it is out
  lut_service(s.lut, bus.registers());
  camera_service(bus.registers());  // between frames: in the vertical blanking
  if (bus.byte(reg::lut_status) != kLutValid) return;
  if (!camera::frame_ready()) return;  // the host build: the next tick asks again
  uint8_t algorithm = bus.byte(reg::algorithm);
  if (algorithm != s.running) {  // the window is not the new algorithm's until its frame ends
    bus.set_byte(reg::result_count, kGrowing);
    asm volatile("" ::: "memory");
    s.running = algorithm;
#if !VISION_FW_EDGES
    s.grid_bottom = false;
#endif
  }
  uint8_t late = bus.byte(reg::late_lines);
  board::FrameDone::clear();
#if VISION_FW_EDGES
  // A band of the frame of segments a camera frame (frames.hpp).
  const EdgeSettings settings = {bus.byte(reg::edge_threshold), bus.byte(reg::min_pixels)};
  bool whole = run_edges_band(s.work.edges, s.band, settings, late, check_bus_after_line);
  bus.set_byte(reg::late_lines, late);
  if (whole) {
    bus.set_byte(reg::result_count, s.work.edges.result_count);
    bus.set_byte(reg::frame_counter, static_cast<uint8_t>(bus.byte(reg::frame_counter) + 1));
    board::FrameDone::set();
  }
#else
  bool grid = algorithm == kGrid;
  bool bottom = s.grid_bottom;
  run_frame(s.work, grid, bus.byte(grid ? reg::grid_threshold : reg::min_pixels), bottom, late, check_bus_after_line);
  uint8_t count = s.work.regions.regions.result_count;
  if (grid) {
    count = bottom ? kGridRows : kGridHalfRows;
    s.grid_bottom = !bottom;
  }
  bus.set_byte(reg::late_lines, late);
  bus.set_byte(reg::result_count, count);
  bus.set_byte(reg::frame_counter, static_cast<uint8_t>(bus.byte(reg::frame_counter) + 1));
  board::FrameDone::set();
#endif
  mcu::wake();
}

void App::on_uart_receive(uint8_t byte) { slave().receive(byte, mcu::clock::ticks()); }

}  // namespace vision_fw
