// The host's fixed-point products (mcu/hal/multiply.hpp): an int64 product
// and an arithmetic shift, the AVR's bits.
#pragma once
#include <stdint.h>

namespace mcu {
namespace port {

inline int32_t multiply_q16(int32_t a, int32_t b) {
  return static_cast<int32_t>((static_cast<int64_t>(a) * b + 0x8000) >> 16);
}

}  // namespace port
}  // namespace mcu
