#include "fix16.hpp"

#include "mcu/hal/system.hpp"

namespace walk {

namespace {

// sig(k / 4) for k = 0..32, in 2^-16 steps (eq. 7.30). 16-bit entries:
// a word from flash is one LPM pair, a 32-bit one a memcpy_P (90 cycles).
constexpr uint8_t kSigmoidSteps = 32;
const uint16_t kSigmoid[kSigmoidSteps + 1] MCU_FLASH = {
    32768, 36843, 40793, 44511, 47911, 50941, 53581, 55834, 57724, 59287, 60565,
    61598, 62428, 63090, 63615, 64030, 64357, 64614, 64816, 64974, 65097, 65194,
    65269, 65328, 65374, 65410, 65438, 65459, 65476, 65489, 65500, 65508, 65514};

// sin(pi k / 64) for k = 0..33 (33: the mirror of 31, for the step past
// 1/2), in 2^-16 steps; the peak, 1, as 65535 to fit 16 bits.
constexpr uint8_t kSineSteps = 32;
const uint16_t kSinePi[kSineSteps + 2] MCU_FLASH = {
    0,     3216,  6424,  9616,  12785, 15924, 19024, 22078, 25080, 28020, 30893, 33692,
    36410, 39040, 41576, 44011, 46341, 48559, 50660, 52639, 54491, 56212, 57798, 59244,
    60547, 61705, 62714, 63572, 64277, 64827, 65220, 65457, 65535, 65457};

constexpr int32_t kPi16 = 205887;  // pi 2^16

}  // namespace

Fix16 fix16_divide(Fix16 a, Fix16 b) {
  if (b.raw == 0) return Fix16::from_raw(a.raw < 0 ? INT32_MIN : INT32_MAX);
  return Fix16::from_raw(static_cast<int32_t>(static_cast<int64_t>(a.raw) * Fix16::kOne / b.raw));
}

Fix16 sigmoid(Fix16 t) {
  const bool negative = t.raw < 0;
  const uint32_t u = negative ? static_cast<uint32_t>(-t.raw) : static_cast<uint32_t>(t.raw);
  int32_t v;
  const uint32_t index = u >> 14;  // quarters
  if (index >= kSigmoidSteps) {
    v = mcu::flash_read(&kSigmoid[kSigmoidSteps]);
  } else {
    const int32_t lo = mcu::flash_read(&kSigmoid[index]), hi = mcu::flash_read(&kSigmoid[index + 1]);
    // (hi - lo) < 2^12, the fraction < 2^14: a 16 x 16 product.
    const uint16_t fraction = static_cast<uint16_t>(u & 0x3FFF);
    v = lo + static_cast<int32_t>((static_cast<uint32_t>(static_cast<uint16_t>(hi - lo)) * fraction + 0x2000) >> 14);
  }
  return Fix16::from_raw(negative ? Fix16::kOne - v : v);
}

Fix16 sin_pi_unit(Fix16 u) {
  int32_t r = u.raw;
  if (r <= 0 || r >= Fix16::kOne) return Fix16(0);
  if (r > Fix16::kOne / 2) r = Fix16::kOne - r;  // sin(pi (1 - u)) = sin(pi u)
  const uint8_t index = static_cast<uint8_t>(r >> 10);  // 64ths, 0..32
  const uint16_t fraction = static_cast<uint16_t>(r & 0x3FF);
  const int32_t lo = mcu::flash_read(&kSinePi[index]), hi = mcu::flash_read(&kSinePi[index + 1]);
  // |hi - lo| < 2^12, the fraction < 2^10: a 16 x 16 product.
  const int16_t rise = static_cast<int16_t>(hi - lo);
  return Fix16::from_raw(lo + ((static_cast<int32_t>(rise) * fraction + 0x200) >> 10));
}

namespace km {

namespace {
// To [-pi, pi] for Q3.28.
Fix16 wrapped(Fix16 x) {
  while (x.raw > kPi16) x.raw -= 2 * kPi16;
  while (x.raw < -kPi16) x.raw += 2 * kPi16;
  return x;
}
}  // namespace

Fix16 sin(Fix16 x) { return to_fix16(km::sin(to_fixed(wrapped(x)))); }
Fix16 cos(Fix16 x) { return to_fix16(km::cos(to_fixed(wrapped(x)))); }

Fix16 atan2(Fix16 y, Fix16 x) {
  // Scale-free: both halved until they fit Q3.28's [-8, 8).
  int32_t yr = y.raw, xr = x.raw;
  constexpr int32_t kFour = int32_t(4) << 16;
  while (yr >= kFour || yr <= -kFour || xr >= kFour || xr <= -kFour) {
    yr /= 2;
    xr /= 2;
  }
  return to_fix16(km::atan2(to_fixed(Fix16::from_raw(yr)), to_fixed(Fix16::from_raw(xr))));
}

Fix16 sqrt(Fix16 x) {
  // sqrt(x) = 2^k sqrt(x / 4^k) with x / 4^k < 8.
  int32_t r = x.raw;
  uint8_t k = 0;
  while (r >= (int32_t(4) << 16)) {
    r /= 4;
    ++k;
  }
  Fix16 root = to_fix16(km::sqrt(to_fixed(Fix16::from_raw(r))));
  root.raw *= int32_t(1) << k;
  return root;
}

}  // namespace km
}  // namespace walk
