// Random leg poses for the kinematics' tests and benchmarks (tests/unit,
// host/bench/bench_kinematics.cpp): one definition, so a test and the
// bench it is compared with draw from the same distribution.
#pragma once
#include <random>

#include "cm5_os/walk/dh.hpp"

namespace leg_samples {

// Joints around the walking crouch, as a walk's steps ask for them.
inline void random_step(std::mt19937& rng, double q[6]) {
  std::uniform_real_distribution<double> u(-1, 1);
  walk::walking_crouch(q);
  q[walk::kHipYaw] += 0.4 * u(rng);
  q[walk::kHipRoll] += 0.25 * u(rng);
  q[walk::kHipPitch] += 0.5 * u(rng);
  q[walk::kKnee] += 0.6 * u(rng);
  q[walk::kAnklePitch] += 0.5 * u(rng);
  q[walk::kAnkleRoll] += 0.25 * u(rng);
}

}  // namespace leg_samples
