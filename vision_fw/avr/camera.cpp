// READ Line on the ATmega8 (thesis 10.2): the camera's bytes read from PIND
// on exact cycles after HREF, two LUT look-ups a pixel pair, no pixel clock:
// 32 cycles a pair, two pairs a pass, and in the cycles the look-ups leave
// the run encoder's hint for each block of four pixels (run_encoder.hpp).
#include "camera.hpp"

#include <avr/io.h>
#include "boards/camera/board.hpp"
#include "colour_lut.hpp"
#include "run_encoder.hpp"

namespace vision_fw {
namespace camera {

static_assert(kCyclesPerByte == 8, "the loop below is scheduled for 8 cycles a byte");
static_assert(board::kCameraDataMask == 0xF0, "the loop reads the data from PIND's upper nibble");
static_assert(&board::Busy::Port::port == &mcu::gpio::PortB::port, "the loop sets Busy with sbi PORTB");
static_assert(kHintBlock == 4 && kHintCount * kHintBlock == kImageWidth, "a pass reads one block of four pixels");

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

bool read_line(uint8_t* classes, const uint8_t* lut, uint8_t* hints) {
  bool on_time = true;
  board::Busy::clear();
  while (board::CameraHref::read()) on_time = false;  // late: this line is lost, take the next
  // The operands in registers of their own: the loop takes Y (saved and
  // restored around it), so no operand may be given r28 or r29.
  register uint8_t blocks asm("r16") = kHintCount;
  register uint8_t lut_hi asm("r17") = static_cast<uint8_t>(reinterpret_cast<uintptr_t>(lut) >> 8);
  register uint8_t* hint asm("r24") = hints - 1;  // the first pass stores hint -1
  // A bus byte's interrupt would break the count: the caller has turned
  // interrupts off (docs/vision_fw.md: the bus and the camera).
  // Byte k of the line is on the port during cycles [8k, 8k + 8) after
  // HREF rose; the HREF poll sees the edge 0..2 cycles late, so the reads
  // land 3..5 cycles into each byte. A pair's bytes: Cb at c0, Y0 at c8,
  // Cr at c16, Y1 at c24 (the comments' cycle of each instruction, in a
  // pass of two pairs, A at c0..c31 and B at c32..c63). The table is
  // 256-byte aligned (colour_lut.cpp), so Z = lut + (Y >> 1) << 8 | Cr << 4
  // | Cb (the 2048-entry table, colour_lut.hpp) is ZL = Cr | Cb, ZH = (Y >>
  // 5) + hi8(lut): no carry to add. Each Y goes straight into ZH; B's pixel
  // 1 is looked up and stored in the next pass's first cycles (Z unchanged
  // until its Y0 arrives). 55 cycles of a pass's 64 are the look-ups, the
  // stores and the loop; 7 of the other 9 make the run encoder's hint for
  // the last pass's block of four pixels (run_encoder.hpp): cp, cpc, cpc,
  // cpc leave Z set only when each pixel equals the one before it (a cpc
  // never sets Z), and the status register is stored as the hint. r19..r22
  // hold the block's classes (A0 A1 B0 B1), r23 the pixel before it. The
  // first pass enters after the hint's compare and B1's store (there is
  // none before it); its hint (-1) and the next (0, against no pixel) mean
  // nothing.
  asm volatile(
      "push r28\n\t"
      "push r29\n\t"
      "movw r28, %[hint]\n"
      "1: sbis %[pind], %[href]\n\t"
      "rjmp 1b\n\t"
      "nop\n\t"
      "in r18, %[pind]\n\t"                // c0 Cb of pair 0
      "sbi %[busy_port], %[busy_bit]\n\t"  // c1..c2 reading is work
      "rjmp .+0\n\t"                       // c3..c4
      "rjmp .+0\n\t"                       // c5..c6
      "nop\n\t"                            // c7
      "in r31, %[pind]\n\t"                // c8 Y0 of pair 0
      "nop\n\t"                            // c9
      "rjmp 2f\n"                          // c10..c11
      "3: in r18, %[pind]\n\t"             // c0 Cb of A
      "lpm r22, Z\n\t"                     // c1..c3 the last pass's B1
      "cp r19, r23\n\t"                    // c4 its block: A0 against the pixel before
      "cpc r20, r19\n\t"                   // c5 A1 against A0
      "cpc r21, r20\n\t"                   // c6 B0 against A1
      "cpc r22, r21\n\t"                   // c7 B1 against B0
      "in r31, %[pind]\n\t"                // c8 Y0 of A
      "in r0, __SREG__\n\t"                // c9 the block's hint
      "st X+, r22\n"                       // c10..c11
      "2: swap r31\n\t"                    // c12
      "andi r31, 0x0F\n\t"                 // c13
      "lsr r31\n\t"                        // c14 Y0 >> 1
      "add r31, %[hi]\n\t"                 // c15 ZH of A0
      "in r30, %[pind]\n\t"                // c16 Cr of A
      "swap r18\n\t"                       // c17 Cb >> 4
      "andi r18, 0x0F\n\t"                 // c18
      "andi r30, 0xF0\n\t"                 // c19
      "or r30, r18\n\t"                    // c20 ZL = Cr << 4 | Cb
      "lpm r19, Z\n\t"                     // c21..c23 A0
      "in r31, %[pind]\n\t"                // c24 Y1 of A
      "st X+, r19\n\t"                     // c25..c26
      "swap r31\n\t"                       // c27
      "andi r31, 0x0F\n\t"                 // c28
      "lsr r31\n\t"                        // c29
      "add r31, %[hi]\n\t"                 // c30 ZH of A1
      "mov r23, r22\n\t"                   // c31 the pixel before the next block
      "in r18, %[pind]\n\t"                // c32 Cb of B
      "lpm r20, Z\n\t"                     // c33..c35 A1
      "st X+, r20\n\t"                     // c36..c37
      "swap r18\n\t"                       // c38
      "andi r18, 0x0F\n\t"                 // c39
      "in r31, %[pind]\n\t"                // c40 Y0 of B
      "swap r31\n\t"                       // c41
      "andi r31, 0x0F\n\t"                 // c42
      "lsr r31\n\t"                        // c43
      "add r31, %[hi]\n\t"                 // c44 ZH of B0
      "st Y+, r0\n\t"                      // c45..c46 the hint
      "nop\n\t"                            // c47
      "in r30, %[pind]\n\t"                // c48 Cr of B
      "andi r30, 0xF0\n\t"                 // c49
      "or r30, r18\n\t"                    // c50
      "lpm r21, Z\n\t"                     // c51..c53 B0
      "st X+, r21\n\t"                     // c54..c55
      "in r31, %[pind]\n\t"                // c56 Y1 of B
      "swap r31\n\t"                       // c57
      "andi r31, 0x0F\n\t"                 // c58
      "lsr r31\n\t"                        // c59
      "add r31, %[hi]\n\t"                 // c60 ZH of B1
      "dec %[blocks]\n\t"                  // c61
      "brne 3b\n\t"                        // c62..c63
      "lpm r22, Z\n\t"                     // the last pixel
      "st X+, r22\n\t"
      "cp r19, r23\n\t"                    // the last block's hint
      "cpc r20, r19\n\t"
      "cpc r21, r20\n\t"
      "cpc r22, r21\n\t"
      "in r0, __SREG__\n\t"
      "st Y+, r0\n\t"
      "ldi %[blocks], %[end]\n\t"
      "st Y, %[blocks]\n\t"                // hint 40: the line's end
      "pop r29\n\t"
      "pop r28\n\t"
      : "+x"(classes), [blocks] "+d"(blocks)
      : [pind] "I"(_SFR_IO_ADDR(PIND)), [href] "I"(board::CameraHref::kBit), [hi] "r"(lut_hi),
        [busy_port] "I"(_SFR_IO_ADDR(PORTB)), [busy_bit] "I"(board::Busy::kBit), [hint] "r"(hint),
        [end] "i"(kHintEnd)
      : "r18", "r19", "r20", "r21", "r22", "r23", "r30", "r31", "memory");
  return on_time;
}

// The raw nibbles for the edges: byte k of the line at cycle k x
// kRawCyclesPerByte after HREF (the reads 3..5 cycles into their byte, as
// above), two bytes a pass: the even byte's nibble swapped down, the odd
// one's kept up, or'ed and stored; Busy set again in each pass's spare
// cycles (where the first pass would otherwise idle), the rest of them
// waited out (rjmp .+0: 2 cycles a word). 5,121 cycles from HREF to the end.
bool read_raw_line(uint8_t* packed) {
  TCCR1B = 1 << CS11;  // line_clock: Timer1 at clk/8 (idempotent)
  static_assert(kLineClockCycles == 8, "Timer1's prescaler");
  constexpr uint8_t kFirstWait = kRawCyclesPerByte - 5, kSecondWait = kRawCyclesPerByte - 8;  // c5.., c(N + 5)..
  static_assert(kRawCyclesPerByte >= 8 && kRawCyclesPerByte % 2 == 0, "a pass of 2 x 8 cycles or more");
  if (board::CameraHref::read()) return false;  // late: this line is lost
  board::Busy::clear();
  register uint8_t bytes asm("r25") = kBytesPerLine / 2;
  asm volatile(
      "1: sbis %[pind], %[href]\n\t"
      "rjmp 1b\n\t"
      "nop\n"
      "2: in r18, %[pind]\n\t"             // c0 Cb or Cr
      "swap r18\n\t"                       // c1
      "andi r18, 0x0F\n\t"                 // c2
      "sbi %[busy_port], %[busy_bit]\n\t"  // c3..c4 reading is work
      ".rept %[first] / 2\n\t"
      "rjmp .+0\n\t"
      ".endr\n\t"
      ".if %[first] %% 2\n\t"
      "nop\n\t"
      ".endif\n\t"
      "in r19, %[pind]\n\t"                // cN Y
      "andi r19, 0xF0\n\t"
      "or r18, r19\n\t"
      "st X+, r18\n\t"
      ".rept %[second] / 2\n\t"
      "rjmp .+0\n\t"
      ".endr\n\t"
      "dec %[bytes]\n\t"
      "brne 2b\n\t"                        // c(2N - 2)..c(2N - 1)
      : "+x"(packed), [bytes] "+r"(bytes)
      : [pind] "I"(_SFR_IO_ADDR(PIND)), [href] "I"(board::CameraHref::kBit), [busy_port] "I"(_SFR_IO_ADDR(PORTB)),
        [busy_bit] "I"(board::Busy::kBit), [first] "i"(kFirstWait), [second] "i"(kSecondWait)
      : "r18", "r19", "memory");
  return true;
}

uint16_t line_clock() { return TCNT1; }

}  // namespace camera
}  // namespace vision_fw
