#include "fixed.hpp"

#include <string.h>

#include "mcu/hal/system.hpp"

namespace walk {

namespace {

constexpr int32_t kPi = 843314857;        // pi * 2^28
constexpr int32_t kHalfPi = 421657428;
constexpr int32_t kQuarterPi = 210828714;
constexpr int32_t kTwoPi = 1686629713;

// atan(2^-i) * 2^28 for i < 10; beyond, atan(2^-i) rounds to 2^(28-i).
constexpr uint8_t kAtanTable = 10;
const int32_t kAtan[kAtanTable] MCU_FLASH = {210828714, 124459457, 65760959, 33381290, 16755422,
                                             8385879,   4193963,   2097109,  1048571,  524287};
constexpr uint8_t kCordicSteps = 28;

// v >> n, arithmetic, with whole bytes first: avr-gcc shifts by a variable
// count one bit at a time (6 cycles a bit), by 8 and 16 with moves.
inline int32_t shift_right(int32_t v, uint8_t n) {
  if (n >= 16) {
    v >>= 16;
    n = static_cast<uint8_t>(n - 16);
  }
  if (n >= 8) {
    v >>= 8;
    n = static_cast<uint8_t>(n - 8);
  }
  return v >> n;
}

inline uint32_t magnitude(int32_t v) { return v < 0 ? static_cast<uint32_t>(-v) : static_cast<uint32_t>(v); }

// To [-pi, pi].
inline int32_t wrap(int32_t r) {
  while (r > kPi) r -= kTwoPi;
  while (r < -kPi) r += kTwoPi;
  return r;
}

// The Taylor series on [-pi/4, pi/4], Horner form: the first terms left
// out (t^11/11!, t^12/12!) are below 2e-9 there.
Fixed sin_series(Fixed t) {
  const Fixed s = t * t;
  Fixed p = Fixed(-1.0 / 5040) + s * Fixed(1.0 / 362880);
  p = Fixed(1.0 / 120) + s * p;
  p = Fixed(-1.0 / 6) + s * p;
  p = Fixed(1) + s * p;
  return t * p;
}
Fixed cos_series(Fixed t) {
  const Fixed s = t * t;
  Fixed p = Fixed(1.0 / 40320) - s * Fixed(1.0 / 3628800);
  p = Fixed(-1.0 / 720) + s * p;
  p = Fixed(1.0 / 24) + s * p;
  p = Fixed(-1.0 / 2) + s * p;
  return Fixed(1) + s * p;
}

// sin of r in [-pi, pi], by symmetry from [0, pi/4].
Fixed sin_wrapped(int32_t r) {
  const bool negative = r < 0;
  if (negative) r = -r;
  if (r > kHalfPi) r = kPi - r;
  const Fixed v = r > kQuarterPi ? cos_series(Fixed::from_raw(kHalfPi - r)) : sin_series(Fixed::from_raw(r));
  return negative ? -v : v;
}

}  // namespace

// Out of line on purpose: inlined with a constant operand (LTO does),
// avr-gcc 5.4 widens to its 64 x 64 multiply (__muldi3) instead of the
// 32 x 32 -> 64 one (__mulsidi3).
__attribute__((noinline)) Fixed fixed_multiply(Fixed a, Fixed b) {
  const int64_t product = static_cast<int64_t>(a.raw) * b.raw + (int64_t(1) << (Fixed::kFractionBits - 1));
  return Fixed::from_raw(static_cast<int32_t>(product >> Fixed::kFractionBits));
}

Fixed fixed_divide(Fixed a, Fixed b) {
  if (b.raw == 0) return Fixed::from_raw(a.raw < 0 ? INT32_MIN : INT32_MAX);
  return Fixed::from_raw(static_cast<int32_t>(static_cast<int64_t>(a.raw) * Fixed::kOne / b.raw));
}

namespace km {

Fixed sin(Fixed x) { return sin_wrapped(wrap(x.raw)); }

Fixed cos(Fixed x) { return sin_wrapped(wrap(wrap(x.raw) + kHalfPi)); }

Fixed atan2(Fixed y, Fixed x) {
  int32_t xr = x.raw, yr = y.raw;
  if (xr == 0 && yr == 0) return Fixed(0);
  // Normalise the larger component to [2^28, 2^29): the gain of the
  // rotations (1.647) times sqrt 2 keeps the vector below 2^31.
  uint32_t m = magnitude(xr) | magnitude(yr);
  while (m < (uint32_t(1) << 28)) {
    m <<= 1;
    xr *= 2;
    yr *= 2;
  }
  while (m >= (uint32_t(1) << 29)) {
    m >>= 1;
    xr >>= 1;
    yr >>= 1;
  }
  int32_t angle = 0;
  if (xr < 0) {  // a quarter turn into the right half plane first
    const int32_t t = xr;
    if (yr >= 0) {
      xr = yr;
      yr = -t;
      angle = kHalfPi;
    } else {
      xr = -yr;
      yr = t;
      angle = -kHalfPi;
    }
  }
  for (uint8_t i = 0; i < kCordicSteps; ++i) {
    const int32_t dx = shift_right(xr, i), dy = shift_right(yr, i);
    const int32_t step = i < kAtanTable ? mcu::flash_read(&kAtan[i]) : int32_t(1) << (Fixed::kFractionBits - i);
    if (yr > 0) {
      xr += dy;
      yr -= dx;
      angle += step;
    } else {
      xr -= dy;
      yr += dx;
      angle -= step;
    }
  }
  return Fixed::from_raw(angle);
}

Fixed sqrt(Fixed x) {
  if (x.raw <= 0) return Fixed(0);
  // x = m 4^-k with m in [1/4, 1).
  uint32_t m = static_cast<uint32_t>(x.raw);
  int8_t k = 0;
  while (m < (uint32_t(1) << (Fixed::kFractionBits - 2))) {
    m <<= 2;
    ++k;
  }
  while (m >= (uint32_t(1) << Fixed::kFractionBits)) {
    m >>= 2;
    --k;
  }
  const Fixed mf = Fixed::from_raw(static_cast<int32_t>(m));
  // 1/sqrt(m): the chord through (1/4, 2) and (1, 1), 17 % at worst, then
  // y (3 - m y^2) / 2 four times (0.17 -> 0.04 -> 3e-3 -> 1e-5 -> 2e-10).
  Fixed y = Fixed(7.0 / 3) - mf * Fixed(4.0 / 3);
  for (uint8_t i = 0; i < 4; ++i) {
    const Fixed twice = y * (Fixed(3) - mf * (y * y));
    y = Fixed::from_raw(twice.raw >> 1);  // y > 0: a shift, not avr-gcc's division
  }
  const int32_t root = (mf * y).raw;  // sqrt(m)
  return Fixed::from_raw(k >= 0 ? shift_right(root, static_cast<uint8_t>(k)) : root * (int32_t(1) << -k));
}

Fixed acos(Fixed x) {
  if (x > Fixed(1)) x = Fixed(1);
  if (x < Fixed(-1)) x = Fixed(-1);
  return atan2(sqrt((Fixed(1) - x) * (Fixed(1) + x)), x);
}

}  // namespace km
}  // namespace walk
