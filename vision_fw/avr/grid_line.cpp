// The module's grid line on the ATmega8 (thesis 10.2.2, table 10.2):
// grid_module_line in assembly, for flash (avr-gcc's C of the same steps,
// grid_count_line and grid_end_line, took some 600 B; this is some 190).
// Every pixel its nibble count, saturating at 15 (some 24 cycles a counted
// pixel); after a band's fifth line its row over the history, each cell's
// byte from the mask of its objects at or above the threshold and table
// 10.2's orders. The host build runs grid_count_line (vision_fw/host), the
// simavr tests hold the rows equal to the host's grid.
#include <stddef.h>

#include "colour_lut.hpp"
#include "grid.hpp"
#include "mcu/hal/system.hpp"

namespace vision_fw {
namespace {

static_assert(kOrange == 1 && kGreen == 4 && kWhite == 5 && kBlack == 6 && kMagenta == 8 && kCyan == 7 &&
                  kYellow == 2 && kBlue == 3,
              "the bit tables follow the object codes");
// Table 10.2 as four runs of 8 bytes, read with lpm Z+: the background's
// bits (object o: bit o - 1) and objects in its order, then the
// foreground's; an object is 7 bytes past the bit that found it.
constexpr uint8_t kTables[4 * kGridObjects] MCU_FLASH = {
    0x08, 0x10, 0x20, 0x80, 0x40, 0x02, 0x04, 0x01,                      // background bits
    kGreen, kWhite, kBlack, kMagenta, kCyan, kYellow, kBlue, kOrange,    // background order
    0x01, 0x04, 0x02, 0x40, 0x80, 0x20, 0x10, 0x08,                      // foreground bits
    kOrange, kBlue, kYellow, kCyan, kMagenta, kBlack, kWhite, kGreen,    // foreground order
};

using State = GridHalfState;
static_assert(offsetof(State, storage) == 0 && offsetof(State, x) == offsetof(State, threshold) + 1 &&
                  offsetof(State, line_in_band) == offsetof(State, threshold) + 2 &&
                  offsetof(State, row) == offsetof(State, threshold) + 3 &&
                  offsetof(State, lines) == offsetof(State, threshold) + 4,
              "the assembly's field offsets");
static_assert(kGridColumns == 32 && kCellSize == 5 && kGridHistoryBytes == 128 && kGridObjects == 8,
              "32 cells of 5 pixels, 4 history bytes a cell");

}  // namespace

void grid_module_line(GridHalfState& s, const uint8_t* classes) {
  register uint8_t* fields asm("r30") = &s.threshold;
  register uint8_t* base asm("r24") = s.storage;
  register const uint8_t* line asm("r22") = classes;
  register const uint8_t* tables asm("r16") = kTables;
  // X the band's history (the cell's 4 bytes, then the cell column read),
  // Z the line (then the fields, then the tables), Y the row written.
  asm volatile(
      "ldd r18, Z+3\n\t"  // row
      "cpi r18, %[rows]\n\t"
      "brlo 0f\n\t"
      "rjmp 90f\n"
      "0:\n\t"
      "ldi r19, 32\n\t"
      "mul r18, r19\n\t"
      "movw r26, %[base]\n\t"
      "add r26, r0\n\t"
      "adc r27, r1\n\t"
      "clr r1\n\t"
      "push r30\n\t"
      "push r31\n\t"
      "movw r30, %[line]\n\t"
      "ldi r18, 32\n"
      "1:\n\t"  // a cell: its 5 pixels
      "ldi r19, 5\n"
      "2:\n\t"
      "ld r20, Z+\n\t"
      "subi r20, 1\n\t"  // object 1..8 -> 0..7; unknown and codes past 8 are not counted
      "cpi r20, 8\n\t"
      "brsh 4f\n\t"
      "bst r20, 0\n\t"  // T: the pair's high nibble
      "lsr r20\n\t"
      "add r26, r20\n\t"
      "adc r27, r1\n\t"
      "ld r21, X\n\t"
      "brts 3f\n\t"
      "inc r21\n\t"  // the low nibble, back to 15 if it wrapped
      "mov r23, r21\n\t"
      "andi r23, 0x0F\n\t"
      "brne 5f\n\t"
      "dec r21\n\t"
      "rjmp 5f\n"
      "3:\n\t"
      "cpi r21, 0xF0\n\t"
      "brsh 5f\n\t"
      "subi r21, 0xF0\n"  // + 0x10
      "5:\n\t"
      "st X, r21\n\t"
      "sub r26, r20\n\t"
      "sbc r27, r1\n"
      "4:\n\t"
      "dec r19\n\t"
      "brne 2b\n\t"
      "adiw r26, 4\n\t"
      "dec r18\n\t"
      "brne 1b\n\t"
      "pop r31\n\t"
      "pop r30\n\t"
      "ldd r18, Z+4\n\t"  // lines
      "inc r18\n\t"
      "std Z+4, r18\n\t"
      "ldd r18, Z+2\n\t"  // line_in_band
      "inc r18\n\t"
      "std Z+2, r18\n\t"
      "cpi r18, 5\n\t"
      "brlo 91f\n\t"
      "std Z+2, r1\n\t"
      "ldd r19, Z+0\n\t"  // threshold; r23 = threshold << 4 (<= 15)
      "mov r23, r19\n\t"
      "swap r23\n\t"
      "ldd r25, Z+3\n\t"  // row + 1
      "inc r25\n\t"
      "std Z+3, r25\n\t"
      "push r28\n\t"
      "push r29\n\t"
      "subi r26, 0x80\n\t"  // X back to the band's history
      "sbci r27, 0\n\t"
      "movw r28, r26\n\t"
      "ldi r18, 32\n"
      "6:\n\t"  // a cell: its mask from 4 bytes at X
      "clr r20\n\t"
      "ldi r21, 1\n"
      "7:\n\t"
      "ld r22, X+\n\t"
      "mov r24, r22\n\t"
      "andi r24, 0x0F\n\t"
      "cp r24, r19\n\t"
      "brlo 8f\n\t"
      "or r20, r21\n"
      "8:\n\t"
      "lsl r21\n\t"
      "cp r22, r23\n\t"  // a high nibble >= t exactly when its byte >= t << 4
      "brlo 9f\n\t"
      "or r20, r21\n"
      "9:\n\t"
      "lsl r21\n\t"
      "brne 7b\n\t"
      "clr r24\n\t"
      "tst r20\n\t"
      "breq 12f\n\t"
      "movw r30, %[tables]\n"
      "10:\n\t"  // the background: the first of its order in the mask
      "lpm r0, Z+\n\t"
      "and r0, r20\n\t"
      "breq 10b\n\t"
      "adiw r30, 7\n\t"
      "lpm r24, Z\n\t"
      "mov r21, r24\n\t"  // alone: the foreground is the background
      "eor r20, r0\n\t"
      "breq 11f\n\t"
      "movw r30, %[tables]\n\t"
      "adiw r30, 16\n"
      "13:\n\t"  // the foreground: the first other of its order
      "lpm r0, Z+\n\t"
      "and r0, r20\n\t"
      "breq 13b\n\t"
      "adiw r30, 7\n\t"
      "lpm r21, Z\n"
      "11:\n\t"
      "swap r21\n\t"
      "or r24, r21\n"
      "12:\n\t"
      "st Y+, r24\n\t"  // over the history read: byte c after bytes 4c .. 4c + 3
      "dec r18\n\t"
      "brne 6b\n\t"
      "cpi r25, %[rows]\n\t"  // the next band's history, from the next row on
      "brsh 14f\n\t"
      "ldi r18, 128\n"
      "15:\n\t"
      "st Y+, r1\n\t"
      "dec r18\n\t"
      "brne 15b\n"
      "14:\n\t"
      "pop r29\n\t"
      "pop r28\n\t"
      "rjmp 91f\n"
      "90:\n\t"
      "std Z+1, r1\n"  // x = 0 (grid_end_line's)
      "91:"
      : [fields] "+z"(fields), [base] "+r"(base), [line] "+r"(line)
      : [tables] "r"(tables), [rows] "M"(kGridHalfRows)
      : "r0", "r18", "r19", "r20", "r21", "r26", "r27", "memory");
}

}  // namespace vision_fw
