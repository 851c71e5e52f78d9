// The edges' pixel parts on the AVR (edges.hpp), in assembly: the scan
// (eq. 10.3 on every 2x2 block of the line, one call a line; edges.cpp
// takes the points it marks) and the direction look-up (eq. 10.4, some 35
// cycles: avr-gcc's loop took 170 and 120 B); vision_fw/host/edge_scan.cpp
// has both in C.
//
// The scan:
// A pass takes one pixel pair p (pixels 2p, 2p + 1): pair p's four packed
// bytes (above: Y0|Cb, Y1|Cr; this line the same) are in r2..r9 unpacked,
// pair p + 1's are loaded and unpacked into r10..r17, then
//   pixel 2p:     |yA0 - yL1| + |yA1 - yL0| + 2 (|bA0 - bL0| + |rA0 - rL0|)
//                 (within a pair Cr and Cb are one value: a = b, c = d)
//   pixel 2p + 1: |yA1 - yL2| + |yA2 - yL1| + |bA0 - bL1| + |bA1 - bL0|
//                 + |rA0 - rL1| + |rA1 - rL0|
// (edges.cpp's cross: |a - d| + |b - c| on each channel), each compared
// with the threshold into the carry and rotated into the byte of eight
// points; pair p + 1 moves down (movw). 85 cycles a pair, some 6,900 a line.
#include <stddef.h>
#include "edges.hpp"

namespace vision_fw {

static_assert(kImageWidth == 160 && kEdgePointBytes == 20, "20 bytes of 8 points, 4 pairs each");
static_assert(offsetof(EdgeState, points) == offsetof(EdgeState, lines) + 2 * kPackedLineBytes,
              "the last pass reads 2 bytes past lines[1]: they are points'");

void edge_scan(const uint8_t* above, const uint8_t* line, uint8_t threshold, uint8_t* points) {
  register const uint8_t* a asm("r30") = above;
  register const uint8_t* l asm("r24") = line;
  register uint8_t* out asm("r26") = points;
  register uint8_t below asm("r21") = static_cast<uint8_t>(threshold - 1);  // C = below < m: m >= threshold
  asm volatile(
      ".macro edge_absd d, x, y\n\t"  // d = |x - y| (nibbles: the sign is the N flag)
      "mov \\d, \\x\n\t"
      "sub \\d, \\y\n\t"
      "brpl 9f\n\t"
      "neg \\d\n"
      "9:\n\t"
      ".endm\n\t"
      ".macro edge_unpack y, c\n\t"  // a packed byte in y: y = its high nibble, c = its low one
      "mov \\c, \\y\n\t"
      "and \\c, r22\n\t"
      "swap \\y\n\t"
      "and \\y, r22\n\t"
      ".endm\n\t"
      "push r28\n\t"
      "push r29\n\t"
      "movw r28, %[l]\n\t"
      "ldi r22, 0x0F\n\t"
      "ld r2, Z+\n\t"  // pair 0
      "edge_unpack r2, r4\n\t"
      "ld r3, Z+\n\t"
      "edge_unpack r3, r5\n\t"
      "ld r6, Y+\n\t"
      "edge_unpack r6, r8\n\t"
      "ld r7, Y+\n\t"
      "edge_unpack r7, r9\n\t"
      "ldi r25, %[bytes]\n"
      "1: ldi r24, 4\n"  // four pairs a byte of points
      "2: ld r10, Z+\n\t"  // pair p + 1 (past the line after the last pair: its bit is cleared)
      "edge_unpack r10, r12\n\t"
      "ld r11, Z+\n\t"
      "edge_unpack r11, r13\n\t"
      "ld r14, Y+\n\t"
      "edge_unpack r14, r16\n\t"
      "ld r15, Y+\n\t"
      "edge_unpack r15, r17\n\t"
      "edge_absd r18, r2, r7\n\t"  // pixel 2p
      "edge_absd r19, r3, r6\n\t"
      "add r18, r19\n\t"
      "edge_absd r20, r4, r8\n\t"
      "edge_absd r19, r5, r9\n\t"
      "add r20, r19\n\t"
      "lsl r20\n\t"
      "add r18, r20\n\t"
      "cp r21, r18\n\t"
      "ror r23\n\t"
      "edge_absd r18, r3, r14\n\t"  // pixel 2p + 1
      "edge_absd r19, r10, r7\n\t"
      "add r18, r19\n\t"
      "edge_absd r19, r4, r16\n\t"
      "add r18, r19\n\t"
      "edge_absd r19, r12, r8\n\t"
      "add r18, r19\n\t"
      "edge_absd r19, r5, r17\n\t"
      "add r18, r19\n\t"
      "edge_absd r19, r13, r9\n\t"
      "add r18, r19\n\t"
      "cp r21, r18\n\t"
      "ror r23\n\t"
      "movw r2, r10\n\t"  // pair p + 1 is the next pass's p
      "movw r4, r12\n\t"
      "movw r6, r14\n\t"
      "movw r8, r16\n\t"
      "dec r24\n\t"
      "breq 3f\n\t"  // (the pass is longer than a branch reaches)
      "rjmp 2b\n"
      "3: st X+, r23\n\t"
      "dec r25\n\t"
      "breq 4f\n\t"
      "rjmp 1b\n"
      "4:\n\t"
      "andi r23, 0x7F\n\t"  // pixel 159: no block
      "st -X, r23\n\t"
      "pop r29\n\t"
      "pop r28\n\t"
      ".purgem edge_absd\n\t"
      ".purgem edge_unpack\n\t"
      : "+z"(a), "+x"(out), [l] "+r"(l)
      : "r"(below), [bytes] "i"(kEdgePointBytes)
      : "r2", "r3", "r4", "r5", "r6", "r7", "r8", "r9", "r10", "r11", "r12", "r13", "r14", "r15", "r16", "r17",
        "r18", "r19", "r20", "r22", "r23", "memory");
}

// An edge point's direction: the block's bytes A0..A3 (above: Y0|Cb, Y1|Cr
// of pair x / 2 and of the next), L0..L3 (this line) in r18..r25; for an
// even x the block lies within one pair (A2, A3 = A0, A1: Cb's and Cr's
// b = a, d = c), and its Y are bytes 0, 1, for an odd x bytes 1, 2. Each
// channel's Gx = a - d, Gy = b - c; the first of the largest |Gx| + |Gy|
// gives dx = Gy - Gx, dy = Gx + Gy. Some 60 cycles and then edge_direction
// (avr-gcc's C took some 200, its pointers on the stack).
uint8_t edge_point_direction(const uint8_t* above, const uint8_t* line, uint8_t x) {
  const uint8_t pair = static_cast<uint8_t>(x & 0xFE);
  register const uint8_t* a asm("r30") = above + pair;
  register const uint8_t* l asm("r26") = line + pair;
  register int8_t dx asm("r24");
  register int8_t dy asm("r22");
  asm volatile(
      "ld r18, Z\n\t"  // A0
      "ldd r19, Z+1\n\t"  // A1
      "ld r22, X+\n\t"  // L0
      "ld r23, X+\n\t"  // L1
      "sbrc %[x], 0\n\t"
      "rjmp 1f\n\t"
      "movw r20, r18\n\t"  // even: A2, A3 = A0, A1
      "movw r24, r22\n\t"  // L2, L3 = L0, L1
      "movw r26, r18\n\t"  // Y: a, b from A0, A1
      "movw r30, r22\n\t"  // c, d from L0, L1
      "rjmp 2f\n"
      "1: ldd r20, Z+2\n\t"  // odd: A2, A3, L2, L3
      "ldd r21, Z+3\n\t"
      "ld r24, X+\n\t"
      "ld r25, X\n\t"
      "mov r26, r19\n\t"  // Y: a, b from A1, A2
      "mov r27, r20\n\t"
      "mov r30, r23\n\t"  // c, d from L1, L2
      "mov r31, r24\n"
      "2: swap r26\n\t"  // the Y nibbles
      "andi r26, 0x0F\n\t"
      "swap r27\n\t"
      "andi r27, 0x0F\n\t"
      "swap r30\n\t"
      "andi r30, 0x0F\n\t"
      "swap r31\n\t"
      "andi r31, 0x0F\n\t"
      "andi r18, 0x0F\n\t"  // Cb, Cr: the low nibbles
      "andi r19, 0x0F\n\t"
      "andi r20, 0x0F\n\t"
      "andi r21, 0x0F\n\t"
      "andi r22, 0x0F\n\t"
      "andi r23, 0x0F\n\t"
      "andi r24, 0x0F\n\t"
      "andi r25, 0x0F\n\t"
      "sub r26, r31\n\t"  // Y: Gx = a - d, Gy = b - c: the best so far in r26, r27
      "sub r27, r30\n\t"
      "mov r30, r26\n\t"  // its |Gx| + |Gy| in r30
      "sbrc r30, 7\n\t"
      "neg r30\n\t"
      "mov r31, r27\n\t"
      "sbrc r31, 7\n\t"
      "neg r31\n\t"
      "add r30, r31\n\t"
      "sub r19, r25\n\t"  // Cr: a = A1, b = A3, c = L1, d = L3
      "sub r21, r23\n\t"
      "mov r31, r19\n\t"
      "sbrc r31, 7\n\t"
      "neg r31\n\t"
      "mov r0, r21\n\t"
      "sbrc r0, 7\n\t"
      "neg r0\n\t"
      "add r31, r0\n\t"
      "cp r30, r31\n\t"  // larger: carry
      "brcc 3f\n\t"
      "mov r30, r31\n\t"
      "mov r26, r19\n\t"
      "mov r27, r21\n"
      "3: sub r18, r24\n\t"  // Cb: a = A0, b = A2, c = L0, d = L2
      "sub r20, r22\n\t"
      "mov r31, r18\n\t"
      "sbrc r31, 7\n\t"
      "neg r31\n\t"
      "mov r0, r20\n\t"
      "sbrc r0, 7\n\t"
      "neg r0\n\t"
      "add r31, r0\n\t"
      "cp r30, r31\n\t"
      "brcc 4f\n\t"
      "mov r26, r18\n\t"
      "mov r27, r20\n"
      "4: mov %[dx], r27\n\t"  // dx = Gy - Gx, dy = Gx + Gy
      "sub %[dx], r26\n\t"
      "mov %[dy], r26\n\t"
      "add %[dy], r27\n\t"
      : [dx] "=&r"(dx), [dy] "=&r"(dy), "+z"(a), "+x"(l)
      : [x] "r"(x)
      : "r0", "r18", "r19", "r20", "r21", "r23", "r25", "memory");
  return edge_direction(dx, dy);
}

// The bin within the quadrant by halves (the borders increase: two or three
// 8 x 8-bit multiplies, 322 ax as 66 ax + 256 ax), then the quadrant.
uint8_t edge_direction(int8_t dx, int8_t dy) {
  static_assert(kEdgeBorderTan[0] == 13 && kEdgeBorderTan[1] == 43 && kEdgeBorderTan[2] == 96 && kEdgeBorderTan[3] == 322,
                "the borders in the assembly");
  uint8_t q;
  asm("mov r20, %[dx]\n\t"  // ax
      "sbrc r20, 7\n\t"
      "neg r20\n\t"
      "mov r21, %[dy]\n\t"  // ay
      "sbrc r21, 7\n\t"
      "neg r21\n\t"
      "ldi %[q], 64\n\t"
      "mul r21, %[q]\n\t"
      "movw r18, r0\n\t"  // ay x 64
      "clr %[q]\n\t"
      "ldi r21, 43\n\t"
      "mul r20, r21\n\t"
      "cp r0, r18\n\t"  // carry: 43 ax < ay x 64
      "cpc r1, r19\n\t"
      "brcc 1f\n\t"
      "ldi %[q], 2\n\t"
      "ldi r21, 96\n\t"
      "mul r20, r21\n\t"
      "cp r0, r18\n\t"
      "cpc r1, r19\n\t"
      "brcc 2f\n\t"
      "inc %[q]\n\t"
      "ldi r21, 66\n\t"
      "mul r20, r21\n\t"
      "add r1, r20\n\t"  // 322 ax
      "cp r0, r18\n\t"
      "cpc r1, r19\n\t"
      "brcc 2f\n\t"
      "inc %[q]\n\t"
      "rjmp 2f\n"
      "1: ldi r21, 13\n\t"
      "mul r20, r21\n\t"
      "cp r0, r18\n\t"
      "cpc r1, r19\n\t"
      "brcc 2f\n\t"
      "inc %[q]\n"
      "2: clr r1\n\t"
      "sbrc %[dy], 7\n\t"  // below the x axis: clockwise
      "neg %[q]\n\t"
      "sbrs %[dx], 7\n\t"
      "rjmp 3f\n\t"
      "neg %[q]\n\t"  // left of the y axis: 8 - q
      "subi %[q], 0xF8\n"
      "3: andi %[q], 0x0F\n\t"
      : [q] "=&d"(q)
      : [dx] "r"(dx), [dy] "r"(dy)
      : "r0", "r18", "r19", "r20", "r21");
  return q;
}

}  // namespace vision_fw
