// cm5_os/walk/fix16.hpp: Q15.16 arithmetic against int64 and <cmath>, the
// sigmoid's table against eq. 7.30, and the walking engine in Fix16 (the
// ATmega128's build) against the double engine in a closed loop: forward,
// sideways, turning, with the IMU's tilt and rates. (The AVR's inline
// multiply is the host's to the bit: tests/simavr/walk_engine_simavr_test.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "cm5_os/walk/fix16.hpp"
#include "cm5_os/walk/walk_controllers.hpp"
#include "cm5_os/walk/walk_engine.hpp"

namespace {

using walk::Fix16;

double d(Fix16 x) { return x.to_double(); }

TEST(WalkFix16, ConstantsRoundToTheNearestStep) {
  EXPECT_EQ(Fix16(1).raw, 65536);
  EXPECT_EQ(Fix16(-3).raw, -3 * 65536);
  EXPECT_EQ(Fix16(0.5).raw, 32768);
  EXPECT_EQ(Fix16(-0.271).raw, -17760);  // -17760.256
  EXPECT_EQ(Fix16(1.0 / 3).raw, 21845);  // 21845.33
  EXPECT_EQ(Fix16().raw, 0) << "value-initialised";
}

TEST(WalkFix16, ProductsAreRoundedHalfUpAndSumsWrapLikeInt32) {
  std::mt19937 rng(6);
  std::uniform_int_distribution<int32_t> any(-(1 << 24), 1 << 24);
  for (int i = 0; i < 20000; ++i) {
    const int32_t a = any(rng), b = any(rng) / 64;
    const int64_t exact = int64_t(a) * b;
    const Fix16 p = Fix16::from_raw(a) * Fix16::from_raw(b);
    // floor(a b / 2^16 + 1/2)
    const double want = std::floor(double(exact) / 65536.0 + 0.5);
    ASSERT_EQ(p.raw, int32_t(want)) << a << " x " << b;
  }
  EXPECT_EQ((Fix16(0.5) * Fix16(-0.5)).raw, -16384);
  EXPECT_EQ((Fix16(-1) * Fix16::from_raw(1)).raw, -1);
  EXPECT_EQ((Fix16::from_raw(1) * Fix16(0.5)).raw, 1) << "half a step rounds up";
  EXPECT_EQ((Fix16::from_raw(-1) * Fix16(0.5)).raw, 0) << "-half a step rounds up too";
  EXPECT_EQ((2 * Fix16(0.75)).raw, Fix16(1.5).raw);
  EXPECT_EQ((Fix16(-0.75) * 3).raw, Fix16(-2.25).raw);
  EXPECT_EQ((1 - Fix16(0.25)).raw, Fix16(0.75).raw);
}

TEST(WalkFix16, DivisionIsWithinAStepAndByZeroSaturates) {
  // Against the quotient of the operands as they are (0.01 is 655 steps).
  for (double a : {1.0, 0.01, -1.0, 0.4, -25.0})  // (all within range)
    for (double b : {0.01, 0.271, -0.1, 7.0, -0.003})
      EXPECT_NEAR(d(Fix16(a) / Fix16(b)), d(Fix16(a)) / d(Fix16(b)), 1.6e-5) << a << " / " << b;
  EXPECT_EQ((Fix16(1) / Fix16(0)).raw, INT32_MAX);
  EXPECT_EQ((Fix16(-1) / Fix16(0)).raw, INT32_MIN);
}

TEST(WalkFix16, FunctionsMatchCmath) {
  for (double x = -7; x <= 7; x += 0.013) {
    EXPECT_NEAR(d(walk::km::sin(Fix16(x))), std::sin(x), 3e-5) << x;
    EXPECT_NEAR(d(walk::km::cos(Fix16(x))), std::cos(x), 3e-5) << x;
  }
  for (double y = -30; y <= 30; y += 0.37)
    for (double x : {-20.0, -1.0, -0.01, 0.02, 0.5, 3.0, 25.0})
      EXPECT_NEAR(d(walk::km::atan2(Fix16(y), Fix16(x))), std::atan2(d(Fix16(y)), d(Fix16(x))), 3e-5) << y << " " << x;
  for (double x : {0.0, 1e-4, 0.25, 2.0, 3.99, 4.0, 100.0, 3000.0})
    EXPECT_NEAR(d(walk::km::sqrt(Fix16(x))), std::sqrt(d(Fix16(x))), 3e-5 * std::max(1.0, std::sqrt(x))) << x;
}

TEST(WalkFix16, SigmoidTableIsWithin8e4OfEq730) {
  double worst = 0;
  for (double t = -12; t <= 12; t += 0.001) {
    const double want = 1 / (1 + std::exp(-t));
    worst = std::max(worst, std::fabs(d(walk::sigmoid(Fix16(t))) - want));
  }
  EXPECT_LT(worst, 8e-4);
  EXPECT_GT(worst, 1e-5) << "a table, not the function";
  EXPECT_EQ(walk::sigmoid(Fix16(0)).raw, 32768);
  EXPECT_EQ(walk::sigmoid(Fix16(2)).raw + walk::sigmoid(Fix16(-2)).raw, 65536) << "symmetric";
}

TEST(WalkFix16, SineTableIsWithin32e5OfSinPiU) {
  double worst = 0;
  for (double u = 0; u <= 1; u += 1e-4) {
    worst = std::max(worst, std::fabs(d(walk::sin_pi_unit(Fix16(u))) - std::sin(M_PI * u)));
    EXPECT_GE(walk::sin_pi_unit(Fix16(u)).raw, 0) << u;
  }
  EXPECT_LT(worst, 3.2e-4);  // (pi / 64)^2 / 8 = 3.0e-4, and the steps
  EXPECT_GT(worst, 1e-5) << "a table, not the function";
  EXPECT_EQ(walk::sin_pi_unit(Fix16(0)).raw, 0);
  EXPECT_EQ(walk::sin_pi_unit(Fix16(1)).raw, 0);
  EXPECT_EQ(walk::sin_pi_unit(Fix16(1.5)).raw, 0) << "outside [0, 1]: 0, as the phase's bumps stop";
  EXPECT_EQ(walk::sin_pi_unit(Fix16(0.3)).raw, walk::sin_pi_unit(Fix16(0.7)).raw) << "mirrored";
}

// The engine in a closed loop (the goals back as the present positions, a
// trunk rocking with the steps, contact at 90 % of a step): Fix16 and
// double side by side, every goal of every cycle compared.
template <typename Real>
struct Loop {
  walk::WalkEngine<Real> engine;
  walk::WalkInput<Real> in;
  walk::WalkOutput<Real> out{};
  double pushed_roll = 0;  // rad on the IMU's roll (and 3 x it on its rate), both feet down
  double pushed_pitch = 0;  // the same on the pitch
  double stance_roll = 0;   // rad on the IMU's roll towards the stance foot, the swing sole kept up

  void step(int k, double vx, double vy, double vyaw) {
    walk::WalkCommand<Real> c;
    c.vx = Real(vx);
    c.vy = Real(vy);
    c.vyaw = Real(vyaw);
    engine.set_command(c);
    const double t = k * 0.01;
    in.dt = Real(0.01);
    in.imu_valid = true;
    in.trunk_pitch = Real(0.03 * std::sin(7 * t));
    in.trunk_roll = Real(0.05 * std::sin(11.6 * t));
    in.pitch_rate = Real(0.21 * std::cos(7 * t));
    in.roll_rate = Real(0.58 * std::cos(11.6 * t));
    const uint8_t stance = engine.state().stance == walk::Side::kLeft ? 0 : 1;
    in.contacts = static_cast<uint8_t>(0x0F << (4 * stance));
    if (engine.state().phase >= Real(0.9)) in.contacts = 0xFF;
    if (pushed_roll != 0) {
      in.trunk_roll = in.trunk_roll + Real(pushed_roll);
      in.roll_rate = in.roll_rate + Real(3 * pushed_roll);
      in.contacts = 0xFF;
    }
    if (stance_roll != 0) {
      in.trunk_roll = in.trunk_roll + Real(stance == 0 ? -stance_roll : stance_roll);
      in.contacts = static_cast<uint8_t>(0x0F << (4 * stance));
    }
    if (pushed_pitch != 0) {
      in.trunk_pitch = in.trunk_pitch + Real(pushed_pitch);
      in.pitch_rate = in.pitch_rate + Real(3 * pushed_pitch);
      in.contacts = 0xFF;
    }
    engine.step(in, out);
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < walk::kLegServos; ++j) in.joints[s][j] = out.joints[s][j];
    in.joints_valid = true;
    in.joints_age = Real(0.01);
  }
};



TEST(WalkFix16, TheEngineInFix16FollowsTheDoubleEngineWithin2Mrad) {
  Loop<Fix16> fixed;
  Loop<double> exact;
  double worst = 0;
  for (int k = 0; k < 1500; ++k) {  // 15 s: the crouch, stepping in place, then each command
    const double vx = k < 500 ? 0.45 : 0.2, vy = k >= 700 && k < 1000 ? 0.15 : 0, vyaw = k >= 1100 ? 0.6 : 0;
    fixed.step(k, vx, vy, vyaw);
    exact.step(k, vx, vy, vyaw);
    ASSERT_EQ(fixed.engine.state().steps, exact.engine.state().steps) << "cycle " << k;
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < walk::kLegServos; ++j)
        worst = std::max(worst, std::fabs(d(fixed.out.joints[s][j]) - exact.out.joints[s][j]));
  }
  EXPECT_GE(exact.engine.state().steps, 40u) << "it walked";
  // Measured 1.25 mrad (a sideways step's end); without ramp_step's extra
  // step the walk starts a cycle late and it is 5.0.
  EXPECT_LT(worst, 2e-3) << "rad, the largest difference of any goal in any cycle";
}

TEST(WalkFix16, TheWideStanceAndTheLateralCatchInFix16FollowTheDoubleOnes) {
  // --walk-set width=0.15,catch_tilt=0.26 on the ATmega128's type: the
  // feet apart (narrowing with the speed) and two pushes' rolls, to the
  // left and to the right, that the catch takes (the strike of the caught
  // step ends it early), in the same cycles and within 2 mrad as in double.
  Loop<Fix16> fixed;
  Loop<double> exact;
  fixed.engine.parameters().width = Fix16(0.15);
  fixed.engine.parameters().catch_tilt = Fix16(0.26);
  exact.engine.parameters().width = 0.15;
  exact.engine.parameters().catch_tilt = 0.26;
  double worst = 0;
  int early = 0;  // exchanges before sync_min_phase: caught steps
  for (int k = 0; k < 1000; ++k) {
    const double vx = k < 600 ? 0.3 : 0.45;
    const double roll = k >= 400 && k < 405 ? -0.3 : (k >= 700 && k < 705 ? 0.3 : 0.0);
    fixed.pushed_roll = exact.pushed_roll = roll;
    const uint32_t steps = exact.engine.state().steps;
    const double phase = exact.engine.state().phase;
    fixed.step(k, vx, 0, 0);
    exact.step(k, vx, 0, 0);
    if (exact.engine.state().steps != steps && phase < 0.55) ++early;
    ASSERT_EQ(fixed.engine.state().steps, exact.engine.state().steps) << "cycle " << k;
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < walk::kLegServos; ++j)
        worst = std::max(worst, std::fabs(d(fixed.out.joints[s][j]) - exact.out.joints[s][j]));
  }
  EXPECT_GE(early, 1) << "the catch took a push";
  EXPECT_GE(exact.engine.state().steps, 25u) << "it walked";
  EXPECT_LT(worst, 2e-3) << "rad, the largest difference of any goal in any cycle";
}

TEST(WalkFix16, TheDelayedHeelStrikeInFix16FollowsTheDoubleOne) {
  // The defaults' delayed heel strike (catch_delay, 8.3.1) on the
  // ATmega128's type: a left stance rolled 0.15 rad towards its foot from
  // phase 0.5 for 0.4 s with the swing sole up: the step waits past the
  // sync's max_wait while the roll lasts, caught, in the same cycles and
  // within 2 mrad as in double.
  Loop<Fix16> fixed;
  Loop<double> exact;
  double worst = 0;
  int pushed_from = -1, longest_wait = 0, wait = 0;
  for (int k = 0; k < 1000; ++k) {
    const walk::WalkState<double>& st = exact.engine.state();
    if (pushed_from < 0 && k > 400 && st.stance == walk::Side::kLeft && st.phase > 0.5) pushed_from = k;
    const double roll = pushed_from >= 0 && k < pushed_from + 40 ? 0.15 : 0.0;
    fixed.stance_roll = exact.stance_roll = roll;
    fixed.step(k, 0.3, 0, 0);
    exact.step(k, 0.3, 0, 0);
    wait = exact.engine.state().phase >= 1 ? wait + 1 : 0;
    longest_wait = std::max(longest_wait, wait);
    ASSERT_EQ(fixed.engine.state().steps, exact.engine.state().steps) << "cycle " << k;
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < walk::kLegServos; ++j)
        worst = std::max(worst, std::fabs(d(fixed.out.joints[s][j]) - exact.out.joints[s][j]));
  }
  EXPECT_GE(exact.engine.state().side_catches, 1) << "the delayed strike caught";
  EXPECT_EQ(fixed.engine.state().side_catches, exact.engine.state().side_catches);
  EXPECT_GT(longest_wait * 0.01, exact.engine.parameters().sync.max_wait + 0.1) << "s at phase 1: the step waited";
  EXPECT_LT(worst, 2e-3) << "rad, the largest difference of any goal in any cycle";
}

TEST(WalkFix16, TheSagittalCatchInFix16FollowsTheDoubleOne) {
  // --walk-set sag_tilt=0.25,sag_clearance=0,sag_gain=0.5,sag_hold=0.5 on
  // the ATmega128's type: two pushes' pitches, back (from the front) and
  // forward (from behind), that the catch takes (its capture-point landing
  // with 1 / omega_0 in Q15.16, the stance leg held towards the measured
  // stance angle, the caught step ended at the strike), in the same cycles
  // and within 2 mrad as in double.
  Loop<Fix16> fixed;
  Loop<double> exact;
  walk::WalkParameters<Fix16>& f = fixed.engine.parameters();
  walk::WalkParameters<double>& e = exact.engine.parameters();
  f.sag_tilt = Fix16(0.25), f.sag_clearance = Fix16(0), f.sag_gain = Fix16(0.5), f.sag_hold = Fix16(0.5);
  e.sag_tilt = 0.25, e.sag_clearance = 0, e.sag_gain = 0.5, e.sag_hold = 0.5;
  double worst = 0;
  int early = 0;  // exchanges before sync_min_phase: caught steps
  for (int k = 0; k < 1000; ++k) {
    const double pitch = k >= 400 && k < 405 ? -0.3 : (k >= 700 && k < 705 ? 0.3 : 0.0);
    fixed.pushed_pitch = exact.pushed_pitch = pitch;
    const uint32_t steps = exact.engine.state().steps;
    const double phase = exact.engine.state().phase;
    fixed.step(k, 0.3, 0, 0);
    exact.step(k, 0.3, 0, 0);
    if (exact.engine.state().steps != steps && phase < 0.55) ++early;
    ASSERT_EQ(fixed.engine.state().steps, exact.engine.state().steps) << "cycle " << k;
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < walk::kLegServos; ++j)
        worst = std::max(worst, std::fabs(d(fixed.out.joints[s][j]) - exact.out.joints[s][j]));
  }
  EXPECT_GE(early, 1) << "the catch took a push";
  EXPECT_GE(exact.engine.state().steps, 25u) << "it walked";
  EXPECT_LT(worst, 2e-3) << "rad, the largest difference of any goal in any cycle";
}

TEST(WalkFix16, TheEnergyStepControlInFix16FollowsTheDoubleOne) {
  // Fig. 7.11's variant (step_control=energy) on the ATmega128's type: its
  // energy error (rate squared less omega_0^2 theta^2, in Q15.16) and the
  // goals it leads to stay with the double engine's (measured: the error
  // within 0.0067 of its 0.69 at most, the goals within 1.2 mrad).
  Loop<Fix16> fixed;
  Loop<double> exact;
  fixed.engine.parameters().step_energy = exact.engine.parameters().step_energy = true;
  double worst = 0, worst_energy = 0, largest_energy = 0;
  for (int k = 0; k < 800; ++k) {
    fixed.step(k, 0.4, 0, 0);
    exact.step(k, 0.4, 0, 0);
    ASSERT_EQ(fixed.engine.state().steps, exact.engine.state().steps) << "cycle " << k;
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < walk::kLegServos; ++j)
        worst = std::max(worst, std::fabs(d(fixed.out.joints[s][j]) - exact.out.joints[s][j]));
    worst_energy = std::max(worst_energy, std::fabs(d(fixed.engine.energy_error()) - exact.engine.energy_error()));
    largest_energy = std::max(largest_energy, std::fabs(exact.engine.energy_error()));
  }
  EXPECT_GT(largest_energy, 0.05) << "the energy error moved";
  EXPECT_LT(worst_energy, 0.02) << "rad^2/s^2";
  EXPECT_LT(worst, 3e-3) << "rad, the largest difference of any goal in any cycle";
}

}  // namespace
