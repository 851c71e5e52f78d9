// The run encoder on the ATmega8 (thesis 10.2.1): the line scanned in
// assembly, two pixels at a time (ld, ld, cp, cpc, brne: 3.5 cycles a
// pixel) in blocks of 8 with the end checked once a block (0.5 a pixel),
// and each run written where it ends. The C loop before took 7 cycles a
// pixel (ld, cp, brne, dec, brne; avr-gcc's own 12) plus some 55 a run.
#include "run_encoder.hpp"

#include <stddef.h>
#include "colour_lut.hpp"

namespace vision_fw {

static_assert(kUnknown == 0, "the encoder skips unknown runs with tst");
static_assert(sizeof(Run) == 4 && offsetof(Run, start) == 0 && offsetof(Run, length) == 1 &&
                  offsetof(Run, object) == 2 && offsetof(Run, region) == 3,
              "the encoder stores a run's four bytes in this order");
static_assert(kImageWidth == 160, "the last run's length is 160 - start");

uint8_t encode_line(Run* runs, const uint8_t* classes, uint8_t& dropped) {
  const uint8_t* p = classes;
  const uint8_t* const end = classes + kImageWidth;
  Run* out = runs;
  uint8_t room = kMaxRunsPerLine;
  uint8_t lost = dropped;
  uint8_t object, next, second, start, x, length, line;
  // Registers: X walks the line, Z the runs. A block of 8 may read up to 8
  // bytes past the line (whatever lies after it: read, never written); a
  // difference found there means the run reached the line's end. T set:
  // the run being kept is the line's last.
  asm volatile(
      "mov %[line], %A[p]\n\t"  // lo8(classes), for x
      "ld %[object], %a[p]+\n\t"
      "clr %[start]\n"
      "1:\n\t"  // a run of `object` from `start`; p is past its first pixel
      "cp %A[p], %A[end]\n\t"
      "cpc %B[p], %B[end]\n\t"
      "breq 4f\n"  // it is the line's last pixel
      "2:\n\t"  // two pixels at a time: Z stays set only if both equal `object`
      "ld %[next], %a[p]+\n\t ld %[second], %a[p]+\n\t cp %[next], %[object]\n\t cpc %[second], %[object]\n\t brne 3f\n\t"
      "ld %[next], %a[p]+\n\t ld %[second], %a[p]+\n\t cp %[next], %[object]\n\t cpc %[second], %[object]\n\t brne 3f\n\t"
      "ld %[next], %a[p]+\n\t ld %[second], %a[p]+\n\t cp %[next], %[object]\n\t cpc %[second], %[object]\n\t brne 3f\n\t"
      "ld %[next], %a[p]+\n\t ld %[second], %a[p]+\n\t cp %[next], %[object]\n\t cpc %[second], %[object]\n\t brne 3f\n\t"
      "cp %A[p], %A[end]\n\t"
      "cpc %B[p], %B[end]\n\t"
      "brlo 2b\n\t"
      "rjmp 4f\n"  // equal up to the end
      "3:\n\t"  // one of the two differs: the first that does is `next`
      "cp %[next], %[object]\n\t"
      "brne 9f\n\t"
      "mov %[next], %[second]\n\t"
      "rjmp 10f\n"
      "9:\n\t"
      "sbiw %A[p], 1\n"  // the second is the next run's
      "10:\n\t"
      "cp %A[end], %A[p]\n\t"
      "cpc %B[end], %B[p]\n\t"
      "brlo 4f\n\t"  // the difference lies past the line
      "mov %[x], %A[p]\n\t"
      "sub %[x], %[line]\n\t"
      "dec %[x]\n\t"  // x of `next`, where the next run starts
      "mov %[length], %[x]\n\t"
      "sub %[length], %[start]\n\t"
      "clt\n\t"
      "rjmp 5f\n"
      "4:\n\t"
      "ldi %[length], 160\n\t"
      "sub %[length], %[start]\n\t"
      "set\n"
      "5:\n\t"  // keep the run (start, length, object)
      "tst %[object]\n\t"
      "breq 7f\n\t"  // unknown: not stored
      "tst %[room]\n\t"
      "breq 6f\n\t"
      "st Z+, %[start]\n\t"
      "st Z+, %[length]\n\t"
      "st Z+, %[object]\n\t"
      "st Z+, %[none]\n\t"
      "dec %[room]\n\t"
      "rjmp 7f\n"
      "6:\n\t"
      "cpi %[lost], 0xFF\n\t"  // the line is full: counted, saturating
      "breq 7f\n\t"
      "inc %[lost]\n"
      "7:\n\t"
      "brts 8f\n\t"
      "mov %[start], %[x]\n\t"
      "mov %[object], %[next]\n\t"
      "rjmp 1b\n"
      "8:"
      : [p] "+x"(p), [out] "+z"(out), [room] "+r"(room), [lost] "+d"(lost), [object] "=&r"(object),
        [next] "=&r"(next), [second] "=&r"(second), [start] "=&r"(start), [x] "=&r"(x), [length] "=&d"(length), [line] "=&r"(line)
      : [end] "r"(end), [none] "r"(static_cast<uint8_t>(kNoRegion))
      : "memory");
  dropped = lost;
  return static_cast<uint8_t>(kMaxRunsPerLine - room);
}

}  // namespace vision_fw
