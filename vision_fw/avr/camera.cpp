// READ Line on the ATmega8 (thesis 10.2): the camera's bytes read from PIND
// on exact cycles after HREF, two LUT look-ups a pixel pair, no pixel clock.
#include "camera.hpp"

#include <avr/io.h>
#include "boards/camera/board.hpp"
#include "colour_lut.hpp"

namespace vision_fw {
namespace camera {

static_assert(kCyclesPerByte == 9, "the loop below is scheduled for 9 cycles a byte");
static_assert(board::kCameraDataMask == 0xF0, "the loop reads the data from PIND's upper nibble");
static_assert(&board::Busy::Port::port == &mcu::gpio::PortB::port, "the loop sets Busy with sbi PORTB");

const uint8_t* module_lut() { return kDefaultFlashLut.entry; }
uint8_t module_class(uint16_t code) { return flash_lut_class(kDefaultFlashLut.entry, code); }

bool frame_ready() { return true; }

void wait_frame() {
  board::Busy::clear();
  while (!board::CameraVsync::read()) {
  }
  while (board::CameraVsync::read()) {
  }
  board::Busy::set();
}

bool read_line(uint8_t* classes, const uint8_t* lut) {
  bool on_time = true;
  board::Busy::clear();
  while (board::CameraHref::read()) on_time = false;  // late: this line is lost, take the next
  uint8_t pairs = kImageWidth / 2;
  uint8_t lut_lo = static_cast<uint8_t>(reinterpret_cast<uintptr_t>(lut));
  uint8_t lut_hi = static_cast<uint8_t>(reinterpret_cast<uintptr_t>(lut) >> 8);
  // A bus byte's interrupt would break the count: the caller has turned
  // interrupts off (docs/vision_fw.md: the bus and the camera).
  // Byte k of the line is on the port during cycles [9k, 9k + 9) after
  // HREF rose; the HREF poll sees the edge 0..2 cycles late, so the reads
  // land 3..5 cycles into each byte. A pair's bytes: Cb at c0, Y0 at c9,
  // Cr at c18, Y1 at c27 (the comments' cycle of each instruction). Z =
  // lut + (Y >> 1) << 8 | Cr << 4 | Cb (the 2048-entry table,
  // colour_lut.hpp): ZL = Cr|Cb + lo8(lut), its carry into ZH (r25 =
  // hi8(lut) + carry, kept for Y1). Y1's look-up and store go in the
  // next pair's first cycles; the first pair enters after them.
  asm volatile(
      "1: sbis %[pind], %[href]\n\t"
      "rjmp 1b\n\t"
      "nop\n\t"
      "in r18, %[pind]\n\t"          // c0 Cb of pair 0
      "ldi r25, 2\n\t"              // c1..c8: no Y1 of a pair before: wait
      "4: dec r25\n\t"              // (c1 + 3 + 2, sbi: c8)
      "brne 4b\n\t"
      "sbi %[busy_port], %[busy_bit]\n\t"  // reading is work
      "in r31, %[pind]\n\t"          // c9 Y0
      "rjmp 2f\n\t"                  // c10..c11
      "3: in r18, %[pind]\n\t"       // c0 Cb
      "swap r19\n\t"                 // c1 the last pair's Y1 ...
      "andi r19, 0x0F\n\t"           // c2
      "lsr r19\n\t"                  // c3 ... >> 1
      "add r19, r25\n\t"             // c4 ... + hi8(lut) + carry = ZH
      "mov r31, r19\n\t"             // c5
      "lpm r0, Z\n\t"                // c6..c8 its class
      "in r31, %[pind]\n\t"          // c9 Y0
      "st X+, r0\n\t"                // c10..c11 the last pair's pixel 1
      "2: swap r18\n\t"              // c12 Cb >> 4
      "andi r18, 0x0F\n\t"           // c13
      "swap r31\n\t"                 // c14 Y0 >> 4
      "andi r31, 0x0F\n\t"           // c15
      "lsr r31\n\t"                  // c16 Y0 >> 1
      "nop\n\t"                      // c17
      "in r30, %[pind]\n\t"          // c18 Cr
      "andi r30, 0xF0\n\t"           // c19
      "or r30, r18\n\t"              // c20 Cr << 4 | Cb
      "add r30, %[lo]\n\t"           // c21 ZL, carry
      "mov r25, %[hi]\n\t"           // c22
      "adc r25, __zero_reg__\n\t"    // c23 hi8(lut) + carry
      "add r31, r25\n\t"             // c24 ZH of pixel 0
      "nop\n\t"                      // c25
      "nop\n\t"                      // c26
      "in r19, %[pind]\n\t"          // c27 Y1
      "lpm r0, Z\n\t"                // c28..c30 pixel 0's class
      "st X+, r0\n\t"                // c31..c32
      "dec %[pairs]\n\t"             // c33
      "brne 3b\n\t"                  // c34..c35
      "swap r19\n\t"                 // the last pair's pixel 1
      "andi r19, 0x0F\n\t"
      "lsr r19\n\t"
      "add r19, r25\n\t"
      "mov r31, r19\n\t"
      "lpm r0, Z\n\t"
      "st X+, r0\n\t"
      : "+x"(classes), [pairs] "+r"(pairs)
      : [pind] "I"(_SFR_IO_ADDR(PIND)), [href] "I"(board::CameraHref::kBit), [lo] "r"(lut_lo), [hi] "r"(lut_hi),
        [busy_port] "I"(_SFR_IO_ADDR(PORTB)), [busy_bit] "I"(board::Busy::kBit)
      : "r18", "r19", "r25", "r30", "r31", "memory");
  return on_time;
}

}  // namespace camera
}  // namespace vision_fw
