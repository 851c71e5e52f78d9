// Fixed point for the walking engine on the ATmega128: Q15.16, a signed
// 32-bit integer counting 2^-16 (1.5e-5) steps, range [-32768, 32768).
//
// Why not float or Fixed (Q3.28, fixed.hpp): the engine's control cycle is
// some 80 multiplies, 80 additions and 45 compares a cycle (issue 6's
// budget is 16,000 cycles). avr-libc's float costs about 100 cycles an
// addition and 45 a compare (calls, with their loads and stores); here an
// addition or a compare is 4 instructions inline. Q3.28 would not hold the
// engine's 1 / dt (100 per s) or its gains (20 per rad), and its product
// goes through libgcc's 64-bit multiply (355 cycles, docs/kinematics.md).
// Q15.16 holds every quantity of the engine (angles, m, s, their rates and
// inverses) with 1.5e-5 resolution, 0.015 mrad for an angle.
//
// A product is rounded to the nearest step, (a b + 2^15) >> 16 exactly, the
// same bits on the host (int64) and the AVR (an inline MUL sequence of 15
// byte products, 82 cycles: mcu/avr/multiply_port.hpp): the host's Fix16
// build is the AVR's to the bit. Division and the transcendental functions run only
// when the engine's constants change, through Q3.28 (fixed.hpp: integer,
// so also the same bits on both).
//
// Target code: no heap, no STL. Conversions from double are meant for
// constants (folded at compile time).
#pragma once
#include <stdint.h>

#include "fixed.hpp"
#include "mcu/hal/multiply.hpp"

namespace walk {

struct Fix16 {
  static constexpr uint8_t kFractionBits = 16;
  static constexpr int32_t kOne = int32_t(1) << kFractionBits;

  int32_t raw;

  // Uninitialised like a float (value-initialised, Fix16(), it is 0): the
  // engine's scratch structs are not cleared a cycle.
  Fix16() = default;
  constexpr Fix16(int value) : raw(static_cast<int32_t>(value) * kOne) {}
  constexpr Fix16(double value)
      : raw(static_cast<int32_t>(value * double(kOne) + (value < 0 ? -0.5 : 0.5))) {}
  static constexpr Fix16 from_raw(int32_t raw) { return Fix16(raw, 0); }
  constexpr double to_double() const { return double(raw) / double(kOne); }

 private:
  constexpr Fix16(int32_t r, int) : raw(r) {}
};

// raw(a) raw(b) 2^-16, rounded half up (floor(a b / 2^16 + 1/2)), modulo
// 2^32 like the additions: the backend's (mcu/hal/multiply.hpp).
__attribute__((always_inline)) inline int32_t fix16_multiply(int32_t a, int32_t b) { return mcu::multiply_q16(a, b); }
Fix16 fix16_divide(Fix16 a, Fix16 b);  // rounded toward 0; by 0 the largest of a's sign

inline constexpr Fix16 operator+(Fix16 a, Fix16 b) { return Fix16::from_raw(a.raw + b.raw); }
inline constexpr Fix16 operator-(Fix16 a, Fix16 b) { return Fix16::from_raw(a.raw - b.raw); }
inline constexpr Fix16 operator-(Fix16 a) { return Fix16::from_raw(-a.raw); }
__attribute__((always_inline)) inline Fix16 operator*(Fix16 a, Fix16 b) {
  return Fix16::from_raw(fix16_multiply(a.raw, b.raw));
}
// By a small integer: exact, a shift or two for a constant (2 a, a 2).
inline constexpr Fix16 operator*(int k, Fix16 a) { return Fix16::from_raw(static_cast<int32_t>(k) * a.raw); }
inline constexpr Fix16 operator*(Fix16 a, int k) { return Fix16::from_raw(a.raw * static_cast<int32_t>(k)); }
inline Fix16 operator/(Fix16 a, Fix16 b) { return fix16_divide(a, b); }
inline Fix16& operator+=(Fix16& a, Fix16 b) { return a = a + b; }
inline Fix16& operator-=(Fix16& a, Fix16 b) { return a = a - b; }
inline Fix16& operator*=(Fix16& a, Fix16 b) { return a = a * b; }
inline constexpr bool operator<(Fix16 a, Fix16 b) { return a.raw < b.raw; }
inline constexpr bool operator>(Fix16 a, Fix16 b) { return a.raw > b.raw; }
inline constexpr bool operator<=(Fix16 a, Fix16 b) { return a.raw <= b.raw; }
inline constexpr bool operator>=(Fix16 a, Fix16 b) { return a.raw >= b.raw; }
inline constexpr bool operator==(Fix16 a, Fix16 b) { return a.raw == b.raw; }
inline constexpr bool operator!=(Fix16 a, Fix16 b) { return a.raw != b.raw; }

// To and from Q3.28 (|x| < 8), rounded.
inline Fixed to_fixed(Fix16 x) { return Fixed::from_raw(x.raw * (int32_t(1) << 12)); }
inline Fix16 to_fix16(Fixed x) { return Fix16::from_raw((x.raw + (int32_t(1) << 11)) >> 12); }
inline Fix16 to_fix16(Fix16 x) { return x; }

// Eq. 7.30's sigmoid 1 / (1 + e^-t) by a table in flash: steps of 1/4 over
// [0, 8], linear between, 1 - sig(-t) below 0, sig(8) past 8; within 8e-4
// of the function (tests/unit/walk_fix16_test.cpp), against avr-libc's
// expf and a division (some 900 cycles).
Fix16 sigmoid(Fix16 t);

// sin(pi u) for u in [0, 1] (the walk pattern's bumps, walk_engine.hpp) by
// a table in flash: steps of 1/64 over [0, 1/2], linear between, mirrored,
// 0 outside [0, 1]; within 3.2e-4 (tests/unit/walk_fix16_test.cpp), against 4 multiplies a
// cycle to turn the double engine's recurrence on.
Fix16 sin_pi_unit(Fix16 u);

namespace km {

// Through Q3.28 (fixed.hpp): for the engine's constants, not its cycle.
Fix16 sin(Fix16 x);
Fix16 cos(Fix16 x);
Fix16 atan2(Fix16 y, Fix16 x);
Fix16 sqrt(Fix16 x);
inline Fix16 fabs(Fix16 x) { return x.raw < 0 ? -x : x; }

}  // namespace km
}  // namespace walk
