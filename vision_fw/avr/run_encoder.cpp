// The run encoder on the ATmega8 (thesis 10.2.1): assembly that skips the
// 4-pixel blocks READ Line found uniform (their hints, run_encoder.hpp:
// ld, sbrs, rjmp, four blocks a pass, some 1.1 cycles a pixel) and scans
// only the blocks where a run ends, pixel by pixel; each run is written
// where it ends. The scan before read every pixel (ld, ld, cp, cpc, brne:
// 4 cycles a pixel with the end check), the C loop before it 7 (ld, cp,
// brne, dec, brne).
#include "run_encoder.hpp"

#include <stddef.h>
#include "colour_lut.hpp"

namespace vision_fw {

static_assert(kUnknown == 0, "the encoder skips unknown runs with tst");
static_assert(sizeof(Run) == 4 && offsetof(Run, start) == 0 && offsetof(Run, length) == 1 &&
                  offsetof(Run, object) == 2 && offsetof(Run, region) == 3,
              "the encoder stores a run's four bytes in this order");
static_assert(kImageWidth == 160 && kHintBlock == 4, "the last run's length is 160 - start; blocks of 4 pixels");

uint8_t encode_line(Run* runs, const uint8_t* classes, uint8_t& dropped) {
  // Every operand in a register of its own: the runs go through Y (saved
  // and restored in the assembly), so none may be given r28 or r29.
  register const uint8_t* p asm("r26") = classes;
  register const uint8_t* hint asm("r30") = line_hints(runs) + 1;
  register Run* out asm("r14") = runs;
  register const uint8_t* base asm("r12") = classes;
  // A run's end is x = X - classes - 1 (X is past `next`): in 8 bits, one
  // sub of classes + 1's low byte (a dec less a run end: 456 cycles a frame).
  register uint8_t base_next asm("r9") = static_cast<uint8_t>(reinterpret_cast<uintptr_t>(classes) + 1);
  register uint8_t room asm("r16") = kMaxRunsPerLine;
  register uint8_t lost asm("r17") = dropped;
  register uint8_t first_hint asm("r11") = static_cast<uint8_t>(reinterpret_cast<uintptr_t>(line_hints(runs)) + 1);
  register uint8_t none asm("r10") = kNoRegion;
  register uint8_t object asm("r18");
  register uint8_t next asm("r19");
  register uint8_t start asm("r20");
  register uint8_t x asm("r21");
  register uint8_t length asm("r22");
  register uint8_t n asm("r24");
  register uint8_t h asm("r25");
  // X walks the line, Z the hints, Y the runs; n counts the pixels left to
  // scan one by one (a block's, or the line's once T is set: the plain scan
  // after the 10th run stored, whose successors overwrite hints). A run of
  // `object` from `start` goes on until a pixel differs.
  asm volatile(
      "push r28\n\t"
      "push r29\n\t"
      "movw r28, %[out]\n\t"
      "clt\n\t"
      "clr %[start]\n\t"
      "ld %[object], X+\n\t"  // pixel 0
      "ldi %[n], 3\n"          // block 0's other pixels: it has no hint
      "1:\n\t"                 // scan n pixels
      "ld %[next], X+\n\t"
      "cp %[next], %[object]\n\t"
      "brne 5f\n"
      "2:\n\t"
      "dec %[n]\n\t"
      "brne 1b\n\t"
      "brts 7f\n"  // the plain scan is at the line's end
      "3:\n\t"     // skip the blocks the run goes through, four a pass
      "ld %[h], Z+\n\t"
      "sbrs %[h], 1\n\t"
      "rjmp 4f\n\t"
      "ld %[h], Z+\n\t"
      "sbrs %[h], 1\n\t"
      "rjmp 4f\n\t"
      "ld %[h], Z+\n\t"
      "sbrs %[h], 1\n\t"
      "rjmp 4f\n\t"
      "ld %[h], Z+\n\t"
      "sbrc %[h], 1\n\t"
      "rjmp 3b\n"
      "4:\n\t"
      "sbrc %[h], 7\n\t"
      "rjmp 7f\n\t"  // kHintEnd: the run reaches the line's end
      "mov %[n], r30\n\t"
      "sub %[n], %[first_hint]\n\t"  // the block: Z is past its hint
      "lsl %[n]\n\t"
      "lsl %[n]\n\t"
      "movw r26, %[base]\n\t"
      "add r26, %[n]\n\t"
      "adc r27, __zero_reg__\n\t"  // X: its first pixel
      "ldi %[n], 4\n\t"
      "rjmp 1b\n"
      "5:\n\t"  // `next` (at X - 1) differs: the run ends before it
      "mov %[x], r26\n\t"
      "sub %[x], %[base_next]\n\t"
      "mov %[length], %[x]\n\t"
      "sub %[length], %[start]\n\t"
      "tst %[object]\n\t"
      "breq 11f\n\t"  // unknown: not stored
      "tst %[room]\n\t"
      "breq 10f\n\t"
      "st Y+, %[start]\n\t"
      "st Y+, %[length]\n\t"
      "st Y+, %[object]\n\t"
      "st Y+, %[none]\n\t"
      "dec %[room]\n\t"
      "cpi %[room], %[plain_at]\n\t"
      "brne 11f\n\t"
      "set\n\t"  // the next run overwrites hints: the rest pixel by pixel
      "ldi %[n], 160\n\t"
      "sub %[n], %[x]\n\t"
      "rjmp 11f\n"
      "10:\n\t"
      "cpi %[lost], 0xFF\n\t"  // the line is full: counted, saturating
      "breq 11f\n\t"
      "inc %[lost]\n"
      "11:\n\t"
      "mov %[start], %[x]\n\t"
      "mov %[object], %[next]\n\t"
      "rjmp 2b\n"
      "7:\n\t"  // the last run, to the line's end
      "ldi %[length], 160\n\t"
      "sub %[length], %[start]\n\t"
      "tst %[object]\n\t"
      "breq 9f\n\t"
      "tst %[room]\n\t"
      "breq 8f\n\t"
      "st Y+, %[start]\n\t"
      "st Y+, %[length]\n\t"
      "st Y+, %[object]\n\t"
      "st Y+, %[none]\n\t"
      "dec %[room]\n\t"
      "rjmp 9f\n"
      "8:\n\t"
      "cpi %[lost], 0xFF\n\t"
      "breq 9f\n\t"
      "inc %[lost]\n"
      "9:\n\t"
      "pop r29\n\t"
      "pop r28"
      : [p] "+x"(p), [hint] "+z"(hint), [room] "+d"(room), [lost] "+d"(lost), [object] "=&r"(object),
        [next] "=&r"(next), [start] "=&r"(start), [x] "=&r"(x), [length] "=&d"(length), [n] "=&d"(n),
        [h] "=&r"(h)
      : [out] "r"(out), [base] "r"(base), [base_next] "r"(base_next),
        [first_hint] "r"(first_hint), [none] "r"(none), [plain_at] "M"(kMaxRunsPerLine - kRunsUnderHints)
      : "memory");
  dropped = lost;
  return static_cast<uint8_t>(kMaxRunsPerLine - room);
}

}  // namespace vision_fw
