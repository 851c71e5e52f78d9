// READ Line on the ATmega8 (thesis 10.2): the camera's bytes read from PIND
// on exact cycles after HREF, two LUT look-ups a pixel pair, no pixel clock:
// 32 cycles a pair, the loop's floor (29 of them work).
#include "camera.hpp"

#include <avr/io.h>
#include "boards/camera/board.hpp"
#include "colour_lut.hpp"

namespace vision_fw {
namespace camera {

static_assert(kCyclesPerByte == 8, "the loop below is scheduled for 8 cycles a byte");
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
  uint8_t lut_hi = static_cast<uint8_t>(reinterpret_cast<uintptr_t>(lut) >> 8);
  // A bus byte's interrupt would break the count: the caller has turned
  // interrupts off (docs/vision_fw.md: the bus and the camera).
  // Byte k of the line is on the port during cycles [8k, 8k + 8) after
  // HREF rose; the HREF poll sees the edge 0..2 cycles late, so the reads
  // land 3..5 cycles into each byte. A pair's bytes: Cb at c0, Y0 at c8,
  // Cr at c16, Y1 at c24 (the comments' cycle of each instruction). The
  // table is 256-byte aligned (colour_lut.cpp), so Z = lut + (Y >> 1) << 8
  // | Cr << 4 | Cb (the 2048-entry table, colour_lut.hpp) is ZL = Cr | Cb,
  // ZH = (Y >> 5) + hi8(lut): no carry to add. Each Y goes straight into
  // ZH; pixel 1's look-up and store go in the next pair's first cycles
  // (Z unchanged until its Y0 arrives), the first pair enters after them.
  asm volatile(
      "1: sbis %[pind], %[href]\n\t"
      "rjmp 1b\n\t"
      "nop\n\t"
      "in r18, %[pind]\n\t"          // c0 Cb of pair 0
      "sbi %[busy_port], %[busy_bit]\n\t"  // c1..c2 reading is work
      "nop\n\t"                      // c3 (no pixel 1 of a pair before)
      "rjmp 2f\n"                    // c4..c5
      "3: in r18, %[pind]\n\t"       // c0 Cb
      "lpm r19, Z\n\t"               // c1..c3 the last pair's pixel 1
      "st X+, r19\n"                 // c4..c5
      "2: swap r18\n\t"              // c6 Cb >> 4
      "andi r18, 0x0F\n\t"           // c7
      "in r31, %[pind]\n\t"          // c8 Y0
      "swap r31\n\t"                 // c9
      "andi r31, 0x0F\n\t"           // c10
      "lsr r31\n\t"                  // c11 Y0 >> 1
      "add r31, %[hi]\n\t"           // c12 ZH of pixel 0
      "nop\n\t"                      // c13
      "nop\n\t"                      // c14
      "nop\n\t"                      // c15
      "in r30, %[pind]\n\t"          // c16 Cr
      "andi r30, 0xF0\n\t"           // c17
      "or r30, r18\n\t"              // c18 ZL = Cr << 4 | Cb
      "lpm r19, Z\n\t"               // c19..c21 pixel 0's class
      "st X+, r19\n\t"               // c22..c23
      "in r31, %[pind]\n\t"          // c24 Y1
      "swap r31\n\t"                 // c25
      "andi r31, 0x0F\n\t"           // c26
      "lsr r31\n\t"                  // c27
      "add r31, %[hi]\n\t"           // c28 ZH of pixel 1
      "dec %[pairs]\n\t"             // c29
      "brne 3b\n\t"                  // c30..c31
      "lpm r19, Z\n\t"               // the last pair's pixel 1
      "st X+, r19\n\t"
      : "+x"(classes), [pairs] "+r"(pairs)
      : [pind] "I"(_SFR_IO_ADDR(PIND)), [href] "I"(board::CameraHref::kBit), [hi] "r"(lut_hi),
        [busy_port] "I"(_SFR_IO_ADDR(PORTB)), [busy_bit] "I"(board::Busy::kBit)
      : "r18", "r19", "r30", "r31", "memory");
  return on_time;
}

}  // namespace camera
}  // namespace vision_fw
