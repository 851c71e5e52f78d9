// Fixed point for the kinematics on the ATmega128 (no FPU; avr-libc's float
// costs about a hundred cycles an operation): Q3.28, a signed 32-bit integer
// counting 2^-28 (3.7e-9) steps, range [-8, 8).
//
// Why Q3.28: one format serves every quantity the leg's FK, Pieper IK and
// PIK handle, in SI units as the float and double builds have them: angles
// up to +-2 pi (a sum of two angles before wrapping), lengths in metres
// (under 0.3), their squares and products (eq. 6.29's quadratic has terms
// of 1e-4 m^2 that must keep five digits), and the rotation matrices'
// entries. 28 fraction bits leave the result limited by the functions
// below (about 1e-8), not by the format; a product is one 32x32->64
// multiply (avr-gcc's __mulsidi3) and a shift.
//
// Fixed is a value type with the operators of a real number, so the
// templates of dh.hpp, pieper.hpp and pik.hpp instantiate for it unchanged:
// the AVR's fixed-point code is the source the double tests check.
// Conversions from double are meant for constants (folded at compile time);
// on the AVR a conversion at run time goes through avr-libc's float.
#pragma once
#include <stdint.h>

namespace walk {

struct Fixed {
  static constexpr uint8_t kFractionBits = 28;
  static constexpr int32_t kOne = int32_t(1) << kFractionBits;

  int32_t raw;

  constexpr Fixed() : raw(0) {}
  constexpr Fixed(int value) : raw(static_cast<int32_t>(value) * kOne) {}
  constexpr Fixed(double value)
      : raw(static_cast<int32_t>(value * double(kOne) + (value < 0 ? -0.5 : 0.5))) {}
  static constexpr Fixed from_raw(int32_t raw) { return Fixed(raw, 0); }
  constexpr double to_double() const { return double(raw) / double(kOne); }

 private:
  constexpr Fixed(int32_t r, int) : raw(r) {}
};

// raw(a) raw(b) 2^-28, rounded: the 64-bit product split into its halves
// by bytes (avr-gcc would shift a 64-bit value a bit at a time).
Fixed fixed_multiply(Fixed a, Fixed b);
Fixed fixed_divide(Fixed a, Fixed b);

inline constexpr Fixed operator+(Fixed a, Fixed b) { return Fixed::from_raw(a.raw + b.raw); }
inline constexpr Fixed operator-(Fixed a, Fixed b) { return Fixed::from_raw(a.raw - b.raw); }
inline constexpr Fixed operator-(Fixed a) { return Fixed::from_raw(-a.raw); }
inline Fixed operator*(Fixed a, Fixed b) { return fixed_multiply(a, b); }
// By a small integer: exact, and 4 * x is fine though 4 is out of range.
inline constexpr Fixed operator*(int k, Fixed a) { return Fixed::from_raw(static_cast<int32_t>(k) * a.raw); }
inline constexpr Fixed operator*(Fixed a, int k) { return Fixed::from_raw(a.raw * static_cast<int32_t>(k)); }
inline constexpr Fixed operator/(Fixed a, int k) { return Fixed::from_raw(a.raw / static_cast<int32_t>(k)); }
inline Fixed operator/(Fixed a, Fixed b) { return fixed_divide(a, b); }
inline Fixed& operator+=(Fixed& a, Fixed b) { return a = a + b; }
inline Fixed& operator-=(Fixed& a, Fixed b) { return a = a - b; }
inline Fixed& operator*=(Fixed& a, Fixed b) { return a = a * b; }
inline Fixed& operator/=(Fixed& a, Fixed b) { return a = a / b; }
inline Fixed& operator/=(Fixed& a, int k) { return a = a / k; }
inline constexpr bool operator<(Fixed a, Fixed b) { return a.raw < b.raw; }
inline constexpr bool operator>(Fixed a, Fixed b) { return a.raw > b.raw; }
inline constexpr bool operator<=(Fixed a, Fixed b) { return a.raw <= b.raw; }
inline constexpr bool operator>=(Fixed a, Fixed b) { return a.raw >= b.raw; }
inline constexpr bool operator==(Fixed a, Fixed b) { return a.raw == b.raw; }
inline constexpr bool operator!=(Fixed a, Fixed b) { return a.raw != b.raw; }

namespace km {

// sin and cos: reduced to [0, pi/4] by symmetry, then the Taylor series of
// sin (to t^9) or cos (to t^10) in Horner form, 6 multiplies; 1e-8.
Fixed sin(Fixed x);
Fixed cos(Fixed x);
// CORDIC in vectoring mode (Volder 1959): 26 shift-and-add rotations, the
// input normalised first so small vectors keep their digits; 1.5e-8 rad.
Fixed atan2(Fixed y, Fixed x);
// 1/sqrt by Newton's iteration (multiplies only) on the argument
// normalised to [1/4, 1), times the argument. sqrt of a negative is 0.
Fixed sqrt(Fixed x);
Fixed acos(Fixed x);  // atan2(sqrt(1 - x^2), x)
inline Fixed fabs(Fixed x) { return x.raw < 0 ? -x : x; }

}  // namespace km
}  // namespace walk
