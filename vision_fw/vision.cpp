#include "vision.hpp"

#include <stddef.h>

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
// The window's bytes are memory's: the regions' records are the results
// themselves (RegionResult's fields in the window's order: 9 bytes on the
// AVR), a grid row its 32 cells. Byte by byte, with no copy on the stack:
// it runs in the receive interrupt on top of a line's growing (RAM).
static_assert(kGridColumns == kWindowSize, "a grid row fills the window");
constexpr bool kRecordsAreResults = sizeof(RegionResult) == kRegionRecordBytes;
static_assert(!kRecordsAreResults || offsetof(RegionResult, pixels) == 1, "the record's bytes in the window's order");

// Byte `at` (0..8) of region record `r`: object, pixels (low byte first),
// centroid x, y, x_min, x_max, y_min, y_max (the host's RegionResult is
// padded).
uint8_t record_byte(const RegionResult& r, uint8_t at) {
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

// In the receive interrupt, as the slave answers a READ. The window shows
// the last frame's results until the next frame starts (through the
// vertical blanking); frame_counter says which frame they are: the
// records from result_index on, zeros past the last. The grid's: row
// result_index when it is one of the rows result_count - 12 ..
// result_count - 1 the last grid frame made (12: rows 0-11, 24: rows
// 12-23; 255 while a frame grows: none), else zeros. The edges image's:
// the last frame of segments' records, 7 bytes each (EdgeResult's, in
// memory in the window's order), whole from the frame of segments' end
// until the next one starts (result_count says: 255 meanwhile). Byte o of
// the memory shown is in the window when o < end.
void ControlTable::read_into(const uint8_t* regs, uint8_t address, uint8_t count, uint8_t* out) {
  uint8_t i = 0;
  for (; i < count && address < reg::results; ++i, ++address) out[i] = regs[address];
  uint8_t index = regs[reg::result_index];
  // At most 23 x 9 + 31 + 32 (result_index's range, the window's; the
  // edges' 7 B records less): no wrap.
  uint8_t o = static_cast<uint8_t>(address - reg::results);
  const State& s = state();
  const uint8_t* base;
  uint8_t end;
#if VISION_FW_EDGES
  static_assert(sizeof(EdgeResult) == kSegmentRecordBytes, "EdgeResult is the window's record, byte for byte");
  const EdgeState& e = s.work.edges;
  base = reinterpret_cast<const uint8_t*>(e.results);
  end = static_cast<uint8_t>(e.result_count * kSegmentRecordBytes);  // at most kMaxEdgeResults
  o = static_cast<uint8_t>(o + index * kSegmentRecordBytes);
#else
  if (s.running == kGrid) {
    uint8_t row = static_cast<uint8_t>(index - (regs[reg::result_count] - kGridHalfRows));
    end = 0;
    base = &s.work.grid.grid.cells[0][0];
    if (row < kGridHalfRows) {
      end = kWindowSize;
      base += static_cast<uint16_t>(row) * kWindowSize;
    }
  } else {
    const RegionState& r = s.work.regions.regions;
    base = reinterpret_cast<const uint8_t*>(r.results);
    uint8_t n = r.result_count < kMaxResults ? r.result_count : kMaxResults;
    end = static_cast<uint8_t>(n * kRegionRecordBytes);
    o = static_cast<uint8_t>(o + index * kRegionRecordBytes);
    if (!kRecordsAreResults) {
      for (; i < count; ++i, ++o)
        out[i] = o < end ? record_byte(r.results[o / kRegionRecordBytes], o % kRegionRecordBytes) : 0;
      return;
    }
  }
#endif
  for (; i < count; ++i, ++o) out[i] = o < end ? base[o] : 0;
}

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
  // The settings saved (dxl::EepromImage), or the factory defaults when
  // the image fails its check or a byte its range.
  if (!dxl::EepromImage<ControlTable>::load(bus.registers())) bus.factory_defaults();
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
  // A new baud rate, once the answer that set it is out; the EEPROM area
  // saved a byte at a time (not while a LUT page loads: an EEPROM write
  // would empty the SPM page buffer).
  if (bus.service() & dxl::kEepromChanged) s.eeprom.save();
  if (bus.byte(reg::lut_status) != kLutLoading) s.eeprom.poll(bus.registers());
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
bool App::on_uart_idle() { return slave().hunt(); }

}  // namespace vision_fw
