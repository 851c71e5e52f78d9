// io_fw's Kalman filter on synthetic IMU data: a known angle trajectory,
// a gyro with a constant bias and noise, an accelerometer with noise and a
// linear-acceleration disturbance, all quantised to 10-bit ADC counts with
// the board's scales (io_fw/boards/gpio/board.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io_fw/boards/gpio/board.hpp"
#include "io_fw/kalman.hpp"

namespace {

namespace board = io_fw::board;
constexpr double kPi = 3.14159265358979323846;
constexpr double kCountsPerG = 102.4;                 // ADXL330 at AREF 3.3 V
constexpr double kGyroCountsPerDegPerSec = 0.62061;   // IDG-300, 2 mV/(deg/s)
constexpr double kGyroRestCounts = 1.5 / 3.3 * 1024;  // 465.45

uint16_t to_counts(double counts) {
  long c = std::lround(counts);
  return static_cast<uint16_t>(c < 0 ? 0 : c > 1023 ? 1023 : c);
}

struct Outcome {
  double max_error_after_convergence_deg = 0;
  double max_accel_only_error_deg = 0;
  double rms_error_deg = 0;
  double final_bias_deg_s = 0;
};

// `truth(t)` in degrees; the gyro's bias in deg/s on top of its rest level.
template <class Truth>
Outcome simulate(Truth truth, double duration_s, double gyro_bias_deg_s, double disturbance_g, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gyro_noise(0, 1.0);     // deg/s
  std::normal_distribution<double> accel_noise(0, 0.02);   // g
  io_fw::KalmanState state{};
  io_fw::KalmanSettings settings = io_fw::kalman_settings(30, 16, 1);
  Outcome run;
  double sum_sq = 0;
  int counted = 0;
  const double dt = 1.0 / io_fw::kFilterHz;
  for (int n = 0; n * dt < duration_s; ++n) {
    double t = n * dt;
    double angle = truth(t);
    double rate = (truth(t + 1e-4) - truth(t - 1e-4)) / 2e-4;
    // Linear acceleration along the board's x axis: a walking trunk's sway.
    double lateral = disturbance_g * std::sin(2 * kPi * 1.5 * t);
    double rad = angle * kPi / 180;
    uint16_t ax = to_counts(board::kAccelZeroCounts + (std::sin(rad) + lateral + accel_noise(rng)) * kCountsPerG);
    uint16_t az = to_counts(board::kAccelZeroCounts + (std::cos(rad) + accel_noise(rng)) * kCountsPerG);
    uint16_t gyro = to_counts(kGyroRestCounts + (rate + gyro_bias_deg_s + gyro_noise(rng)) * kGyroCountsPerDegPerSec);

    io_fw::KalmanInput in;
    in.rate_q8 = (gyro - board::kGyroZeroCounts) * board::kGyroCentidegPerSecPerCountQ8;
    in.measured_angle = io_fw::atan2_cdeg(static_cast<int16_t>(ax - board::kAccelZeroCounts),
                                          static_cast<int16_t>(az - board::kAccelZeroCounts));
    double estimate = io_fw::kalman_step(state, settings, in) / 100.0;
    if (t >= 10.0) {  // after convergence
      double error = std::fabs(estimate - angle);
      run.max_error_after_convergence_deg = std::max(run.max_error_after_convergence_deg, error);
      run.max_accel_only_error_deg = std::max(run.max_accel_only_error_deg, std::fabs(in.measured_angle / 100.0 - angle));
      sum_sq += error * error;
      ++counted;
    }
  }
  run.rms_error_deg = std::sqrt(sum_sq / counted);
  run.final_bias_deg_s = io_fw::kalman_bias(state) / 100.0;
  return run;
}

double sinusoid(double t) { return 30 * std::sin(2 * kPi * 0.5 * t); }
double steps(double t) {
  const double levels[] = {0, 15, -20, 5, 30, -10};
  int i = static_cast<int>(t / 5) % 6;
  return levels[i];
}
// The gyro's true offset from the filter's assumed zero (465 counts), deg/s.
double true_bias(double bias_deg_s) { return bias_deg_s + (kGyroRestCounts - board::kGyroZeroCounts) / kGyroCountsPerDegPerSec; }

TEST(Atan2, MatchesTheLibraryWithinAHundredthOfADegree) {
  double worst = 0;
  for (int y = -512; y <= 512; y += 7)
    for (int x = -512; x <= 512; x += 11) {
      if (x == 0 && y == 0) continue;
      double expected = std::atan2(y, x) * 18000 / kPi;
      double got = io_fw::atan2_cdeg(static_cast<int16_t>(y), static_cast<int16_t>(x));
      double error = std::fabs(got - expected);
      if (error > 18000) error = 36000 - error;  // +-180 deg are one angle
      worst = std::max(worst, error);
    }
  EXPECT_LE(worst, 2.0) << "cdeg";
  EXPECT_EQ(io_fw::atan2_cdeg(0, 0), 0);
  EXPECT_EQ(io_fw::atan2_cdeg(100, 0), 9000);
  EXPECT_EQ(io_fw::atan2_cdeg(0, -100), 18000);
  EXPECT_EQ(io_fw::atan2_cdeg(-100, 100), -4500);
}

TEST(Kalman, FollowsASinusoidWithinTwoDegrees) {
  Outcome run = simulate(sinusoid, 60, 3.0, 0.0, 1);
  EXPECT_LT(run.max_error_after_convergence_deg, 2.0);
  EXPECT_LT(run.rms_error_deg, 0.8);
}

TEST(Kalman, FollowsStepsWithinTwoDegreesOnceSettled) {
  // The gyro sees the steps as short bursts of rate; checked after each
  // step has had 1 s.
  std::mt19937 rng(2);
  io_fw::KalmanState state{};
  io_fw::KalmanSettings settings = io_fw::kalman_settings(30, 16, 1);
  std::normal_distribution<double> noise(0, 0.02);
  double worst = 0;
  const double dt = 1.0 / io_fw::kFilterHz;
  for (int n = 0; n * dt < 60; ++n) {
    double t = n * dt;
    // Each step is a 0.2 s ramp, as a real trunk moves.
    double phase = std::fmod(t, 5.0);
    double from = steps(t - phase - 0.01), to = steps(t);
    double angle = phase < 0.2 ? from + (to - from) * phase / 0.2 : to;
    double rate = phase < 0.2 ? (to - from) / 0.2 : 0;
    double rad = angle * kPi / 180;
    uint16_t ax = to_counts(512 + (std::sin(rad) + noise(rng)) * kCountsPerG);
    uint16_t az = to_counts(512 + (std::cos(rad) + noise(rng)) * kCountsPerG);
    uint16_t gyro = to_counts(kGyroRestCounts + (rate + 3.0 + 50 * noise(rng)) * kGyroCountsPerDegPerSec);
    io_fw::KalmanInput in;
    in.rate_q8 = (gyro - board::kGyroZeroCounts) * board::kGyroCentidegPerSecPerCountQ8;
    in.measured_angle = io_fw::atan2_cdeg(static_cast<int16_t>(ax - 512), static_cast<int16_t>(az - 512));
    double estimate = io_fw::kalman_step(state, settings, in) / 100.0;
    if (t >= 10 && phase >= 1.0) worst = std::max(worst, std::fabs(estimate - angle));
  }
  EXPECT_LT(worst, 2.0);
}

TEST(Kalman, RemovesTheGyroBias) {
  Outcome run = simulate(sinusoid, 60, 3.0, 0.0, 3);
  EXPECT_NEAR(run.final_bias_deg_s, true_bias(3.0), 0.5);
  Outcome still = simulate([](double) { return 10.0; }, 60, -4.0, 0.0, 4);
  EXPECT_NEAR(still.final_bias_deg_s, true_bias(-4.0), 0.5);
  EXPECT_LT(still.max_error_after_convergence_deg, 1.0);
}

TEST(Kalman, BeatsTheAccelerometerAloneUnderLinearAcceleration) {
  // 0.15 g of sway at 1.5 Hz tilts the gravity vector by up to 8.5 degrees.
  Outcome run = simulate(sinusoid, 60, 3.0, 0.15, 5);
  EXPECT_GT(run.max_accel_only_error_deg, 6.0);
  EXPECT_LT(run.max_error_after_convergence_deg, 2.0);
  EXPECT_LT(run.max_error_after_convergence_deg * 3, run.max_accel_only_error_deg);
}

}  // namespace

namespace {

// The filter fed directly (deg, deg/s), no ADC: the falls' cases.
struct Direct {
  io_fw::KalmanState state{};
  io_fw::KalmanSettings settings = io_fw::kalman_settings(30, 16, 1);
  double step(double measured_deg, double rate_deg_s) {
    io_fw::KalmanInput in;
    in.rate_q8 = static_cast<int32_t>(std::lround(rate_deg_s * 100 * 256));
    double m = std::remainder(measured_deg, 360.0);
    in.measured_angle = static_cast<int16_t>(std::lround(m * 100));
    return io_fw::kalman_step(state, settings, in) / 100.0;
  }
};

double angle_between(double a, double b) { return std::fabs(std::remainder(a - b, 360.0)); }

// A roll on past 180 degrees (lying on the back and on over): the estimate
// goes the short way round with the accelerometer, never 360 off.
TEST(Kalman, WrapsAtAHalfTurn) {
  Direct k;
  for (int n = 0; n < 2 * io_fw::kFilterHz; ++n) k.step(170, 0);
  double worst = 0;
  for (int n = 0; n < io_fw::kFilterHz; ++n) {  // 170 -> 190 (-170) in 1 s
    const double truth = 170 + 20.0 * n / io_fw::kFilterHz;
    worst = std::max(worst, angle_between(k.step(truth, 20), truth));
  }
  for (int n = 0; n < io_fw::kFilterHz; ++n) worst = std::max(worst, angle_between(k.step(190, 0), 190));
  EXPECT_LT(worst, 3.0);
}

// The gyro missed a turn (saturated in a fall, or its axes no longer the
// angles' once lying): the accelerometer 90 degrees off for 0.25 s starts
// the filter afresh there; a footfall's 0.1 s jolt of 60 degrees does not.
TEST(Kalman, StartsAfreshWhenItLostTrackButNotOnAJolt) {
  Direct k;
  for (int n = 0; n < 2 * io_fw::kFilterHz; ++n) k.step(0, 0);
  for (int n = 0; n < io_fw::kFilterHz / 10; ++n) k.step(60, 0);
  EXPECT_LT(std::fabs(k.step(0, 0)), 15.0) << "a jolt moves it a little";
  for (int n = 0; n < io_fw::kFilterHz; ++n) k.step(0, 0);
  double at = 0;
  for (int n = 0; n < io_fw::kFilterHz * 3 / 10; ++n) at = k.step(90, 0);
  EXPECT_NEAR(at, 90.0, 2.0) << "after 0.3 s";
}

}  // namespace
