// The AVR's fixed-point products (mcu/hal/multiply.hpp) from its 8 x 8 MUL.
#pragma once
#include <stdint.h>

namespace mcu {
namespace port {

__attribute__((always_inline)) inline int32_t multiply_q16(int32_t a, int32_t b) {
  // The unsigned 48-bit product's bytes 1-5 by columns (each column's byte
  // products into a 3-byte window), 2^15 added for the rounding; then the
  // signed operands' corrections (a < 0: - b 2^32; b < 0: - a 2^32), which
  // touch bytes 4 and 5 only. Byte 0 and the products above byte 5 never
  // reach the result.
  uint32_t r;
  uint8_t low, zero;
  asm("mul  %A3, %A4\n\t"
      "mov  %1, r1\n\t"
      "clr  %A0\n\t"
      "ldi  %2, 0x80\n\t"
      "add  %1, %2\n\t"
      "clr  %2\n\t"
      "adc  %A0, %2\n\t"
      // Column 1 into %1 %A0 %B0.
      "clr  %B0\n\t"
      "mul  %A3, %B4\n\t add %1, r0\n\t adc %A0, r1\n\t adc %B0, %2\n\t"
      "mul  %B3, %A4\n\t add %1, r0\n\t adc %A0, r1\n\t adc %B0, %2\n\t"
      // Column 2 into %A0 %B0 %C0.
      "clr  %C0\n\t"
      "mul  %A3, %C4\n\t add %A0, r0\n\t adc %B0, r1\n\t adc %C0, %2\n\t"
      "mul  %B3, %B4\n\t add %A0, r0\n\t adc %B0, r1\n\t adc %C0, %2\n\t"
      "mul  %C3, %A4\n\t add %A0, r0\n\t adc %B0, r1\n\t adc %C0, %2\n\t"
      // Column 3 into %B0 %C0 %D0.
      "clr  %D0\n\t"
      "mul  %A3, %D4\n\t add %B0, r0\n\t adc %C0, r1\n\t adc %D0, %2\n\t"
      "mul  %B3, %C4\n\t add %B0, r0\n\t adc %C0, r1\n\t adc %D0, %2\n\t"
      "mul  %C3, %B4\n\t add %B0, r0\n\t adc %C0, r1\n\t adc %D0, %2\n\t"
      "mul  %D3, %A4\n\t add %B0, r0\n\t adc %C0, r1\n\t adc %D0, %2\n\t"
      // Column 4 into %C0 %D0, column 5 into %D0 (carries out dropped).
      "mul  %B3, %D4\n\t add %C0, r0\n\t adc %D0, r1\n\t"
      "mul  %C3, %C4\n\t add %C0, r0\n\t adc %D0, r1\n\t"
      "mul  %D3, %B4\n\t add %C0, r0\n\t adc %D0, r1\n\t"
      "mul  %C3, %D4\n\t add %D0, r0\n\t"
      "mul  %D3, %C4\n\t add %D0, r0\n\t"
      // Signs.
      "sbrs %D3, 7\n\t rjmp 1f\n\t sub %C0, %A4\n\t sbc %D0, %B4\n"
      "1:\n\t"
      "sbrs %D4, 7\n\t rjmp 2f\n\t sub %C0, %A3\n\t sbc %D0, %B3\n"
      "2:\n\t"
      "clr  __zero_reg__"
      : "=&r"(r), "=&r"(low), "=&d"(zero)
      : "r"(a), "r"(b)
      : "r0");
  return static_cast<int32_t>(r);
}

}  // namespace port
}  // namespace mcu
