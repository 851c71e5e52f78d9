// Pitch and roll from a 5-DOF IMU: "a Kalman filter on the MCU for the
// pitch and roll" (thesis 3.2.6). One filter an axis, two states (angle and
// gyro bias): predict from the gyro rate, correct with the angle the
// accelerometer's gravity vector gives (atan2 of two axes).
//
// Pure and fixed point: state struct in, output out, no float. Units:
//   angles    centidegrees (cdeg); the state keeps them x 256
//   rates     cdeg/s x 256
//   P         cdeg^2 x 16, cdeg^2/s x 16, (cdeg/s)^2 x 16
// Products go through 64 bits; the divisions are two a step.
#pragma once
#include <stdint.h>

namespace io_fw {

constexpr int32_t kFilterHz = 200;  // every 10th 2 kHz tick

// From the registers imu_accel_noise (standard deviation of the
// accelerometer's angle, 0.1 deg), imu_angle_noise (variance the gyro adds
// to the angle each step, 1/16 cdeg^2) and imu_bias_noise (variance the bias
// walks each step, 1/16 (cdeg/s)^2).
struct KalmanSettings {
  int32_t r;        // measurement variance
  int32_t q_angle;  // process noise of the angle, per step
  int32_t q_bias;   // process noise of the bias, per step
};
KalmanSettings kalman_settings(uint8_t accel_noise_decideg, uint8_t angle_noise, uint8_t bias_noise);

struct KalmanState {
  int32_t angle_q8;  // cdeg x 256
  int32_t bias_q8;   // cdeg/s x 256
  int32_t p00, p01, p11;
  bool started;
  uint8_t lost_steps;  // steps running the accelerometer's angle was far off (kalman.cpp)
};

struct KalmanInput {
  int32_t rate_q8;         // the gyro's rate, cdeg/s x 256
  int16_t measured_angle;  // the accelerometer's angle, cdeg
};

// One step of 1 / kFilterHz; returns the angle, cdeg. The first step starts
// the filter at the measured angle.
int16_t kalman_step(KalmanState& state, const KalmanSettings& settings, const KalmanInput& in);

// The estimated gyro bias, cdeg/s.
inline int16_t kalman_bias(const KalmanState& state) { return static_cast<int16_t>(state.bias_q8 >> 8); }

// atan2(y, x) in cdeg, -18000..18000, from a 33-entry table in flash with
// linear interpolation (error below 0.01 deg).
int16_t atan2_cdeg(int16_t y, int16_t x);

}  // namespace io_fw
