#include "vision.hpp"

#include <string.h>

#include "boards/camera/board.hpp"
#include "mcu/hal/clock.hpp"
#include "mcu/hal/system.hpp"
#include "mcu/hal/uart.hpp"

namespace vision_fw {
namespace {

State& state() { return mcu::instance<State>(); }
Slave& slave() { return mcu::instance<Slave>(); }

// After each camera line, interrupts still off: bus bytes that came while
// it was read and overran the USART cut a packet, which is dropped whole.
void check_bus_after_line() {
  if (mcu::uart::take_overrun()) slave().resync();
}

// A region's 9 bytes in the window: object, pixels (low byte first),
// centroid x, y, x_min, x_max, y_min, y_max.
void put_region(const RegionResult& r, uint8_t* out) {
  const uint8_t bytes[kRegionRecordBytes] = {r.object,       static_cast<uint8_t>(r.pixels),
                                             static_cast<uint8_t>(r.pixels >> 8), r.centroid_x,
                                             r.centroid_y,   r.x_min, r.x_max, r.y_min, r.y_max};
  memcpy(out, bytes, kRegionRecordBytes);
}

// Window byte `at` (0..kWindowSize-1): byte `at` of the regions from record
// `index` on, 0 past the last.
uint8_t window_byte(const RegionState& r, uint8_t index, uint8_t at) {
  while (at >= kRegionRecordBytes) {
    at = static_cast<uint8_t>(at - kRegionRecordBytes);
    ++index;
  }
  if (index >= r.result_count || index >= kMaxResults) return 0;
  uint8_t record[kRegionRecordBytes];
  put_region(r.results[index], record);
  return record[at];
}

}  // namespace

// In the receive interrupt, as the slave answers a READ. The window shows
// the last region frame's results until the next frame's first line (the
// vertical blanking); frame_counter says which frame they are.
void ControlTable::read_into(const uint8_t* regs, uint8_t address, uint8_t count, uint8_t* out) {
  const RegionState& r = state().regions.regions;
  for (uint8_t i = 0; i < count; ++i, ++address) {
    out[i] = address < reg::results ? regs[address]
                                    : window_byte(r, regs[reg::result_index], static_cast<uint8_t>(address - reg::results));
  }
}

// Only region growing is in this image (docs/vision_fw.md).
uint8_t ControlTable::check_write(const uint8_t* regs, uint8_t address, const uint8_t* data, uint8_t count) {
  uint16_t algorithm = dxl::value_after_write(regs, address, data, count, reg::algorithm, 1);
  return algorithm == kRegions ? 0 : dxl::kRangeError;
}

void App::init() {
  Slave& bus = slave();
  bus.init();
  mcu::clock::init();  // the parser's inter-byte timeout
  mcu::uart::init(bus.byte(reg::baud_rate));
  board::FrameDone::clear();
  board::FrameDone::output();
  board::Busy::set();
  board::Busy::output();
  mcu::wake();
}

// One region frame. The bus is heard all along but for the line reads
// (docs/vision_fw.md: the bus and the camera); the test point PB1 is high
// from a frame's end to the next frame's first line, so simavr can time it.
void App::poll() {
  State& s = state();
  Slave& bus = slave();
  bus.service();  // a new baud rate, once the answer that set it is out
  uint8_t late = bus.byte(reg::late_lines);
  board::FrameDone::clear();
  run_regions_frame(s.regions, bus.byte(reg::min_pixels), late, check_bus_after_line);
  board::FrameDone::set();
  bus.set_byte(reg::late_lines, late);
  bus.set_byte(reg::result_count, s.regions.regions.result_count);
  bus.set_byte(reg::frame_counter, static_cast<uint8_t>(bus.byte(reg::frame_counter) + 1));
  mcu::wake();
}

void App::on_uart_receive(uint8_t byte) { slave().receive(byte, mcu::clock::ticks()); }

}  // namespace vision_fw
