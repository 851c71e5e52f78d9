#include "host/simavr/camera_part.hpp"

#include <sim_avr.h>
#include <sim_io.h>

#include <stdexcept>

namespace host {
namespace simavr {
namespace {
constexpr uint16_t kPind = 0x30;  // ATmega8 data-space address of PIND
constexpr uint8_t kVsyncBit = 1 << 2, kHrefBit = 1 << 3;
}  // namespace

CameraPart::CameraPart(AvrChip& chip, CameraTiming timing)
    : chip_(chip), timing_(timing), pending_(kStreamLines * kStreamBytesPerLine, 0) {
  if (timing_.cycles_per_byte == 0 || timing_.cycles_per_byte * kStreamBytesPerLine > timing_.line_cycles)
    throw std::invalid_argument("camera: a line's 320 bytes must fit in its line period");
  if (timing_.data_delay_cycles < -static_cast<int32_t>(timing_.cycles_per_byte) * 4 ||
      timing_.data_delay_cycles > static_cast<int32_t>(timing_.cycles_per_byte) * 4)
    throw std::invalid_argument("camera: the data's delay is within 4 bytes of HREF");
  if (timing_.first_active_line < timing_.vsync_lines ||
      timing_.first_active_line + kStreamLines > timing_.lines_per_frame)
    throw std::invalid_argument("camera: the 120 active lines must follow VSYNC within the frame");
  avr_t* avr = chip_.core();
  if (!avr || avr->ramend < kPind) throw std::invalid_argument("camera: the chip has no PIND at 0x30");
  // simavr's ioport has PIND's read handler: replaced (avr_register_io_read
  // refuses a second one), and put back when the part goes.
  auto& slot = avr->io[AVR_DATA_TO_IO(kPind)].r;
  saved_read_ = reinterpret_cast<void*>(slot.c);
  saved_param_ = slot.param;
  slot.c = &CameraPart::read_pind;
  slot.param = this;
}

CameraPart::~CameraPart() {
  auto& slot = chip_.core()->io[AVR_DATA_TO_IO(kPind)].r;
  slot.c = reinterpret_cast<avr_io_read_t>(saved_read_);
  slot.param = saved_param_;
}

void CameraPart::set_frame(const std::vector<uint8_t>& stream) {
  if (stream.size() != static_cast<size_t>(kStreamLines) * kStreamBytesPerLine)
    throw std::invalid_argument("camera: a frame's stream is 120 x 320 nibbles");
  pending_ = stream;
}

uint8_t CameraPart::port_bits(uint64_t cycle) {
  uint64_t frame = cycle / timing_.frame_cycles();
  if (frame != current_frame_) {  // the stream is latched at each frame's start
    current_ = pending_;
    if (filter_) filter_(current_);
    current_frame_ = frame;
  }
  uint64_t in_frame = cycle % timing_.frame_cycles();
  uint64_t line_slot = in_frame / timing_.line_cycles;
  uint64_t in_line = in_frame % timing_.line_cycles;
  uint8_t bits = line_slot < timing_.vsync_lines ? kVsyncBit : 0;
  const uint64_t href_cycles = static_cast<uint64_t>(timing_.cycles_per_byte) * kStreamBytesPerLine;
  if (line_slot >= timing_.first_active_line && line_slot < timing_.first_active_line + kStreamLines) {
    size_t line = static_cast<size_t>(line_slot - timing_.first_active_line);
    if (in_line < href_cycles) bits |= kHrefBit;
    int64_t at = static_cast<int64_t>(in_line) - timing_.data_delay_cycles;
    if (at >= 0 && at < static_cast<int64_t>(href_cycles)) {
      size_t byte = static_cast<size_t>(at / timing_.cycles_per_byte);
      bits = static_cast<uint8_t>(bits | (current_[line * kStreamBytesPerLine + byte] & 0x0F) << 4);
    }
  }
  return bits;
}

uint8_t CameraPart::read_pind(avr_t* avr, uint16_t addr, void* param) {
  auto* self = static_cast<CameraPart*>(param);
  return static_cast<uint8_t>((avr->data[addr] & 0x03) | self->port_bits(avr->cycle));
}

}  // namespace simavr
}  // namespace host
