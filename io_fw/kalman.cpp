#include "kalman.hpp"

#include "mcu/hal/system.hpp"

namespace io_fw {
namespace {

// atan(i / 32) in cdeg, i = 0..32.
constexpr uint16_t kAtanTable[33] MCU_FLASH = {
    0,    179,  358,  536,  713,  888,  1062, 1234, 1404, 1571, 1735, 1897, 2056, 2211, 2363, 2511, 2657,
    2798, 2936, 3070, 3201, 3327, 3451, 3571, 3687, 3800, 3909, 4016, 4119, 4218, 4315, 4409, 4500};

// atan(num / den) for 0 <= num <= den, den > 0, in cdeg.
int16_t atan_first_octant(int32_t num, int32_t den) {
  int32_t ratio = (num << 15) / den;  // 0..32768
  uint8_t index = static_cast<uint8_t>(ratio >> 10);
  if (index >= 32) return 4500;
  int32_t low = mcu::flash_read(&kAtanTable[index]);
  int32_t high = mcu::flash_read(&kAtanTable[index + 1]);
  return static_cast<int16_t>(low + (((high - low) * (ratio & 1023) + 512) >> 10));
}

// a x b / 2^15 and a x 2^15 / b in 32 bits. 64-bit arithmetic made a
// filter step cost the ATmega8 about 30000 cycles (four 2 kHz ticks, the
// board's ticks then caught up back to back); these cost a few hundred.
// Gains are within +-1 (Q15), the products of the filter fit (docs/io_fw.md).
__attribute__((noinline)) int32_t mul_q15(int32_t gain, int32_t b) {
  if (gain > 32767) gain = 32767;
  else if (gain < -32767) gain = -32767;
  // b = high x 2^15 + low, 0 <= low < 2^15: both products fit in 31 bits
  // for |b| < 2^31.
  int32_t high = b >> 15;
  int32_t low = b & 0x7FFF;
  return gain * high + ((gain * low) >> 15);
}
__attribute__((noinline)) int32_t div_q15(int32_t a, int32_t b) {  // b > 0
  while (b >= 0x10000) {  // keep 15-16 significant bits of the divisor
    a >>= 1;
    b >>= 1;
  }
  // int32_t, not a literal: on the AVR 0xFFFF is an unsigned int, and
  // -0xFFFF is 1 (every negative a became 1 there, never on the host).
  constexpr int32_t kLimit = 0xFFFF;  // |a / b| <= 2: ample for a gain
  if (a > kLimit) a = kLimit;
  else if (a < -kLimit) a = -kLimit;
  return a * 32768 / b;
}

// Initial uncertainty of the bias: (5 deg/s)^2.
constexpr int32_t kInitialBiasVariance = 500L * 500L * 16;

// Angles go round: a half turn either way, cdeg x 256. A robot that rolls
// or somersaults past 180 degrees (a fall, a stand-up) would otherwise
// leave the estimate to come back the long way, 360 degrees off the
// accelerometer's angle, and the posture wrong for seconds.
constexpr int32_t kHalfTurnQ8 = 18000L * 256;
// The accelerometer this far off (cdeg x 256) for kLostSteps running: the
// estimate lost track (the gyros' rates about the board's axes are not the
// angles' rates once the trunk lies: up.z near 0, either angle means
// little), and the filter starts afresh from the accelerometer. A
// footfall's or a push's jolt is over in far less.
constexpr int32_t kLostQ8 = 3000L * 256;
constexpr uint8_t kLostSteps = kFilterHz / 4;
constexpr int32_t kMaxBiasQ8 = 1000L * 256;  // 10 deg/s
int32_t wrapped(int32_t angle_q8) {
  if (angle_q8 > kHalfTurnQ8) return angle_q8 - 2 * kHalfTurnQ8;
  if (angle_q8 < -kHalfTurnQ8) return angle_q8 + 2 * kHalfTurnQ8;
  return angle_q8;
}

}  // namespace

KalmanSettings kalman_settings(uint8_t accel_noise_decideg, uint8_t angle_noise, uint8_t bias_noise) {
  int32_t sigma_cdeg = static_cast<int32_t>(accel_noise_decideg) * 10;
  KalmanSettings s;
  s.r = sigma_cdeg * sigma_cdeg * 16;
  s.q_angle = angle_noise;
  s.q_bias = bias_noise;
  return s;
}

int16_t kalman_step(KalmanState& k, const KalmanSettings& s, const KalmanInput& in) {
  int32_t z_q8 = static_cast<int32_t>(in.measured_angle) * 256;
  if (!k.started) {
    k.angle_q8 = z_q8;
    k.bias_q8 = 0;
    k.p00 = s.r;
    k.p01 = 0;
    k.p11 = kInitialBiasVariance;
    k.started = true;
    k.lost_steps = 0;
    return in.measured_angle;
  }
  // Predict: angle += (rate - bias) dt; P = F P F' + Q.
  k.angle_q8 += (in.rate_q8 - k.bias_q8) / kFilterHz;
  int32_t p11_dt = k.p11 / kFilterHz;
  k.p00 += (p11_dt - 2 * k.p01) / kFilterHz + s.q_angle;
  k.p01 -= p11_dt;
  k.p11 += s.q_bias;

  // Correct with the accelerometer's angle.
  int32_t innovation_variance = k.p00 + s.r;
  if (innovation_variance <= 0) innovation_variance = 1;
  int32_t k0 = div_q15(k.p00, innovation_variance);  // Q15
  int32_t k1 = div_q15(k.p01, innovation_variance);  // 1/s, Q15
  int32_t y = wrapped(z_q8 - wrapped(k.angle_q8));
  const bool far = y > kLostQ8 || y < -kLostQ8;
  k.lost_steps = far ? static_cast<uint8_t>(k.lost_steps + 1) : 0;
  if (k.lost_steps >= kLostSteps) {
    k.started = false;  // the next step starts it again
    return in.measured_angle;
  }
  k.angle_q8 = wrapped(k.angle_q8 + mul_q15(k0, y));
  // A bias past a gyro's (the datasheets' zero-rate offsets are a few
  // deg/s) is the saturated rates of a fall read as one.
  k.bias_q8 += mul_q15(k1, y);
  if (k.bias_q8 > kMaxBiasQ8) k.bias_q8 = kMaxBiasQ8;
  else if (k.bias_q8 < -kMaxBiasQ8) k.bias_q8 = -kMaxBiasQ8;
  int32_t p00 = k.p00;
  int32_t p01 = k.p01;
  k.p00 -= mul_q15(k0, p00);
  k.p01 -= mul_q15(k0, p01);
  k.p11 -= mul_q15(k1, p01);
  return static_cast<int16_t>((k.angle_q8 + 128) >> 8);
}

int16_t atan2_cdeg(int16_t y, int16_t x) {
  int32_t ax = x < 0 ? -static_cast<int32_t>(x) : x;
  int32_t ay = y < 0 ? -static_cast<int32_t>(y) : y;
  if (ax == 0 && ay == 0) return 0;
  int16_t a = ay <= ax ? atan_first_octant(ay, ax) : static_cast<int16_t>(9000 - atan_first_octant(ax, ay));
  if (x < 0) a = static_cast<int16_t>(18000 - a);
  return y < 0 ? static_cast<int16_t>(-a) : a;
}

}  // namespace io_fw
