// A test image for simavr: vision_fw's on-line edge clustering (10.2.3) on
// the camera's stream, its code's cycles on the AVR core with a raw
// 320-byte line and no bands (the module's own image is vision_fw_edges:
// docs/vision_fw.md "The edges on the bus"). Built for
// the ATmega128 (4 KB RAM: the raw 320-byte line and the 639 B state), with
// the vision module's pins: the stream on PIND's upper nibble (HREF PD3,
// VSYNC PD2, host/simavr/camera_part.hpp), PB2 high while working, PB1
// toggled after each frame. The algorithm's code and cycle counts are the
// ATmega8's but for CALL/RET (4 and 5 cycles here, RCALL/RET 3 and 4 there).
#include <avr/io.h>
#include <stdint.h>

#include "vision_fw/edges.hpp"

vision_fw::EdgeState edges_state;
// The last frame's results for the harness (host/vision/simavr_frames.cpp):
// the count, then each result's 7 bytes (x0 y0 x1 y1 direction pixels).
struct EdgesReport {
  uint8_t count;
  vision_fw::EdgeResult results[vision_fw::kMaxEdgeResults];
};
static_assert(sizeof(vision_fw::EdgeResult) == 7, "the harness reads 7-byte results");
__attribute__((used)) EdgesReport edges_report;  // read from outside only
static uint8_t g_line[vision_fw::kStreamBytesPerLine];

// The raw line: every byte's nibble on cycles 8k + 4..6 after HREF rose
// (vision_fw/avr/camera.cpp's byte clock, without the LUT).
static void read_raw_line(uint8_t* out) {
  PORTB &= static_cast<uint8_t>(~(1 << 2));
  while (PIND & (1 << 3)) {
  }
  uint8_t pairs = vision_fw::kStreamBytesPerLine / 2;
  asm volatile(
      "1: sbis %[pind], 3\n\t"
      "rjmp 1b\n\t"
      "sbi %[portb], 2\n\t"
      "2: in r18, %[pind]\n\t"   // c0
      "swap r18\n\t"             // c1
      "andi r18, 0x0F\n\t"       // c2
      "st X+, r18\n\t"           // c3..c4
      ".rept 3\n\tnop\n\t.endr\n\t"  // c5..c7
      "in r18, %[pind]\n\t"      // c8
      "swap r18\n\t"             // c9
      "andi r18, 0x0F\n\t"       // c10
      "st X+, r18\n\t"           // c11..c12
      "dec %[pairs]\n\t"         // c13
      "brne 2b\n\t"              // c14..c15: the next pair at c16
      : "+x"(out), [pairs] "+r"(pairs)
      : [pind] "I"(_SFR_IO_ADDR(PIND)), [portb] "I"(_SFR_IO_ADDR(PORTB))
      : "r18", "memory");
}

int main() {
  DDRB |= (1 << 1) | (1 << 2);
  PORTB |= 1 << 2;
  for (;;) {
    vision_fw::edges_begin_frame(edges_state, vision_fw::EdgeSettings{6, 4});
    PORTB &= static_cast<uint8_t>(~(1 << 2));
    while (!(PIND & (1 << 2))) {
    }
    while (PIND & (1 << 2)) {
    }
    PORTB |= 1 << 2;
    for (uint8_t y = 0; y < vision_fw::kImageHeight; ++y) {
      read_raw_line(g_line);
      vision_fw::edges_add_line(edges_state, g_line);
    }
    vision_fw::edges_end_frame(edges_state);
    edges_report.count = edges_state.result_count;
    for (uint8_t i = 0; i < edges_state.result_count; ++i) edges_report.results[i] = edges_state.results[i];
    PORTB ^= 1 << 1;
  }
}
