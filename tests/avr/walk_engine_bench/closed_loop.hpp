// The bench's closed loop, the same on the AVR (main.cpp) and on the host
// (the simavr test compares the two): the walking engine walking forward at
// 0.4 m/s, the servos reaching their goals by the next cycle, the stance
// foot's four corners down and the swing foot's up until 90 % of its step,
// the trunk level.
#pragma once
#include <stdint.h>

#include "walk/walk_engine.hpp"

namespace walk_engine_bench {

// The engine's type on the ATmega128 (walk_engine.hpp): the image runs it,
// the simavr test runs the same on the host.
using AvrReal = walk::Fix16;

// An angle in whole mrad, rounded half up.
inline int16_t mrad(walk::Fix16 x) { return static_cast<int16_t>((x.raw * int32_t(1000) + 32768) >> 16); }
inline int16_t mrad(float x) { return static_cast<int16_t>(x * 1000.0f + (x < 0 ? -0.5f : 0.5f)); }

template <typename Real>
struct ClosedLoop {
  walk::WalkEngine<Real> engine;
  walk::WalkInput<Real> in;
  walk::WalkOutput<Real> out;

  ClosedLoop() {
    walk::WalkCommand<Real> c;
    c.vx = Real(0.4);
    engine.set_command(c);
  }
  // The sensors before a step.
  void sense() {
    in.dt = Real(0.01);
    in.imu_valid = true;
    // Foot 0 is the left (bits 0-3), 1 the right.
    const walk::WalkState<Real>& st = engine.state();
    const uint8_t stance = st.stance == walk::Side::kLeft ? 0 : 1;
    in.contacts = static_cast<uint8_t>(0x0F << (4 * stance));
    if (st.phase >= Real(0.9)) in.contacts = 0xFF;
  }
  void step() { engine.step(in, out); }
  // The servos reach their goals by the next reading.
  void act() {
    for (uint8_t s = 0; s < 2; ++s)
      for (uint8_t j = 0; j < walk::kLegServos; ++j) in.joints[s][j] = out.joints[s][j];
    in.joints_valid = true;
    in.joints_age = Real(0.01);
  }
};

}  // namespace walk_engine_bench
