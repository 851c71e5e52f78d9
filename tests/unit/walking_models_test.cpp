// The models of the thesis's analysis (host/analysis, docs/walking_models.md):
// the simplest walker's heel strike and passive ramp (7.4, eq. 7.6-7.9,
// 7.20-7.27), the frontal-plane working point and its convergence (8.1-8.4,
// eq. 8.1-8.7, fig. 8.4, 8.5), and the ODE simulator of 5.2.3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "host/analysis/frontal_model.hpp"
#include "host/analysis/ode_walker.hpp"
#include "host/analysis/simplest_walker.hpp"

namespace {

using namespace host::analysis;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180 / kPi;

// ---- The simplest walker (7.4) ----

// On level ground the swing gives back what it took (the contact points at
// the same height), so each heel strike multiplies the kinetic energy by
// cos^2 alpha (eq. 7.7), and the walker stops at the step whose energy no
// longer lifts it over the vertical (eq. 7.5).
TEST(SimplestWalker, HeelStrikeKeepsCosSquaredAlphaOfTheKineticEnergy) {
  WalkerParameters p;
  p.opening_rad = 0.5;
  const double start = 0.8;  // J
  std::vector<double> energies = simulate_walk(p, start, 100);
  const double c2 = std::cos(p.opening_rad) * std::cos(p.opening_rad);
  const double need = p.mass_kg * kGravity * p.leg_m * (1 - std::cos(p.opening_rad / 2));
  int expected_steps = 0;
  for (double e = start; e > need; e *= c2) ++expected_steps;
  ASSERT_EQ(static_cast<int>(energies.size()), expected_steps);
  double e = start;
  for (double k : energies) {
    e *= c2;
    EXPECT_NEAR(k, e, 1e-7 * start);
  }
  StepResult r = simulate_step(p, start);
  EXPECT_LT(r.energy_drift_j, 1e-9);
  EXPECT_NEAR(r.kinetic_after / r.kinetic_before, c2, 1e-12);  // eq. 7.6
  std::printf("simplest walker, alpha 0.5: %d steps from %.1f J, each keeping %.4f of the kinetic energy\n",
              expected_steps, start, c2);
}

// Down a ramp the walker settles where the drop per step pays the heel
// strike: E0 of eq. 7.24, with the drop of the geometry (2 l sin(alpha/2)
// sin gamma), not the printed 2 l cos(alpha/2) sin gamma of eq. 7.20.
TEST(SimplestWalker, RampSteadyStateIsEq724WithTheStepsChord) {
  WalkerParameters p;
  p.opening_rad = 0.6;
  p.slope_rad = 0.06;
  ASSERT_TRUE(ramp_condition(p, false));
  std::vector<double> energies = simulate_walk(p, 0.5, 200);
  ASSERT_EQ(energies.size(), 200u);
  const double e0 = ramp_steady_energy(p, false), printed = ramp_steady_energy(p, true);
  std::printf("ramp alpha 0.6, gamma 0.06: simulated %.6f J, eq. 7.24 with sin %.6f J, as printed (cos) %.6f J\n",
              energies.back(), e0, printed);
  EXPECT_NEAR(energies.back(), e0, 1e-6);
  EXPECT_GT(std::fabs(energies.back() - printed), 0.1 * e0);
  StepResult r = simulate_step(p, e0);
  EXPECT_NEAR(r.kinetic_before - e0, p.mass_kg * kGravity * ramp_drop(p), 1e-7);  // eq. 7.21
}

// Eq. 7.27 decides whether the passive walker goes on: just above its
// threshold slope the walker walks 300 steps, just below it stops, from a
// start with plenty of energy. The threshold of the printed 7.27 is lower:
// between the two the printed condition says "walks" and the walker stops.
TEST(SimplestWalker, PassiveRampConditionEq727DecidesWhetherItWalks) {
  for (double alpha : {0.4, 0.6, 0.8}) {
    const double threshold = ramp_threshold_slope(alpha, false);
    const double printed = ramp_threshold_slope(alpha, true);
    WalkerParameters p;
    p.opening_rad = alpha;
    p.slope_rad = threshold * 1.05;
    EXPECT_EQ(simulate_walk(p, 1.0, 300).size(), 300u) << alpha;
    p.slope_rad = threshold * 0.95;
    EXPECT_LT(simulate_walk(p, 1.0, 300).size(), 300u) << alpha;
    ASSERT_LT(printed, 0.95 * threshold);
    p.slope_rad = (printed + 0.95 * threshold) / 2;
    EXPECT_TRUE(ramp_condition(p, true));
    EXPECT_LT(simulate_walk(p, 1.0, 300).size(), 300u) << alpha;
    std::printf("alpha %.1f: eq. 7.27 threshold slope %.4f rad (printed form %.4f)\n", alpha, threshold, printed);
  }
}

// ---- The frontal plane (8.1-8.4) ----

FrontalParameters frontal(double alpha) {
  FrontalParameters p;  // m = 1 kg, l = 0.2 m, T = 0.1 s
  p.opening_rad = alpha;
  return p;
}

// Fig. 8.3: the more energy, the later the stance leg falls back, the
// larger beta_hs; at rest the mass falls outwards over T.
TEST(FrontalModel, FlightMapGrowsWithTheEnergy) {
  FrontalParameters p = frontal(kPi / 4);
  const double beta0 = frontal_beta0(p);
  EXPECT_NEAR(beta0, 3 * kPi / 8, 1e-15);
  EXPECT_LT(flight_heel_strike_angle(p, frontal_energy(p, 0)), beta0);
  double last = 0;
  for (double v = 0; v < 0.6; v += 0.05) {
    const double b = flight_heel_strike_angle(p, frontal_energy(p, v));
    EXPECT_GT(b, last);
    last = b;
  }
}

// Fig. 8.4 and 8.5 for alpha = pi/4 and pi/3 (m = 1 kg, l = 0.2 m,
// T = 0.1 s): the working point where eq. 8.7 meets the flight map, and
// the flights and heel strikes from rest converging to it.
TEST(FrontalModel, StepsFromRestConvergeToTheWorkingPointOfEq87) {
  for (double alpha : {kPi / 4, kPi / 3}) {
    FrontalParameters p = frontal(alpha);
    WorkingPoint w = working_point(p);
    ASSERT_TRUE(w.found);
    EXPECT_NEAR(steady_state_energy(p, w.beta_hs_rad), w.energy_j, 1e-9);  // on eq. 8.7
    EXPECT_NEAR(heel_strike_energy(p, w.energy_j, w.beta_hs_rad), w.energy_j, 1e-9);  // eq. 8.6
    EXPECT_LT(w.beta_hs_rad, frontal_beta0(p));  // the strike lifts the mass: energy in
    FrontalTrace t = simulate_frontal(p, 80);
    ASSERT_EQ(t.steps.size(), 80u);
    const FrontalStep& last = t.steps.back();
    std::printf("alpha %.4f: working point E %.5f J, beta_hs %.3f deg; after 80 steps from rest E %.5f J, beta_hs %.3f deg\n",
                alpha, w.energy_j, w.beta_hs_rad * kDeg, last.energy_j, last.beta_hs_rad * kDeg);
    EXPECT_NEAR(last.energy_j, w.energy_j, 1e-4);
    EXPECT_NEAR(last.beta_hs_rad * kDeg, w.beta_hs_rad * kDeg, 0.05);
    EXPECT_EQ(last.kind, 'n');
    // It got there: the first step was far from it.
    EXPECT_GT(std::fabs(t.steps.front().beta_hs_rad - w.beta_hs_rad) * kDeg, 2.0);
  }
}

// 8.2: the working point does not depend on the foot clearance (the swing
// leg's length only matters for a premature heel strike, 8.3.1).
TEST(FrontalModel, WorkingPointIsIndependentOfTheFootClearance) {
  double energies[2];
  int i = 0;
  for (double swing_leg : {0.17, 0.19}) {
    FrontalParameters p = frontal(kPi / 3);
    p.swing_leg_m = swing_leg;
    energies[i++] = simulate_frontal(p, 80).steps.back().energy_j;
  }
  EXPECT_NEAR(energies[0], energies[1], 1e-6);
  EXPECT_NEAR(energies[0], working_point(frontal(kPi / 3)).energy_j, 1e-4);
}

// 8.3.1: too much energy gives a delayed heel strike (energy only lost),
// too little a premature one on the short leg.
TEST(FrontalModel, DelayedAndPrematureHeelStrikes) {
  FrontalParameters p = frontal(kPi / 4);
  FrontalTrace fast = simulate_frontal(p, 3, 0.5);
  EXPECT_EQ(fast.steps[0].kind, 'd');
  EXPECT_GT(fast.steps[0].duration_s, p.period_s);
  EXPECT_LT(fast.steps[1].energy_j, fast.steps[0].energy_j);
  p.swing_leg_m = 0.195;  // 5 mm of clearance: the short leg lands early
  FrontalTrace slow = simulate_frontal(p, 1, 0.0);
  EXPECT_EQ(slow.steps[0].kind, 'p');
  EXPECT_LT(slow.steps[0].duration_s, p.period_s);
}

// ---- The ODE simulator of 5.2.3 ----

// 7.4: without energy in, each heel strike takes its share and nothing
// gives it back: the walker slows step by step and stops. The first strike
// (the swing leg locked, the foot landing flat) keeps cos^2 alpha of the
// kinetic energy, as eq. 7.7 says for the massless legs.
TEST(OdeWalker, HeelStrikeLossStopsItWithoutAnkleTorque) {
  OdeWalkerParameters p;
  OdeWalkerRun r = run_ode_walker(p, 5.0);
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.stopped);
  ASSERT_GE(r.strikes.size(), 2u);
  EXPECT_LE(r.strikes.size(), 10u);
  for (std::size_t i = 1; i < r.strikes.size(); ++i)
    EXPECT_LT(r.strikes[i].kinetic_before, r.strikes[i - 1].kinetic_before) << "strike " << i;
  const OdeHeelStrike& s = r.strikes.front();
  const double c2 = std::cos(s.opening_rad) * std::cos(s.opening_rad);
  std::printf("ODE walker: %zu steps, stopped after %.2f m; first heel strike at alpha %.3f kept %.3f of the kinetic "
              "energy, cos^2 alpha %.3f\n",
              r.strikes.size(), r.walked_m, s.opening_rad, s.kinetic_after / s.kinetic_before, c2);
  EXPECT_NEAR(s.kinetic_after / s.kinetic_before, c2, 0.05);
}

// 7.4.2: a constant stance-ankle torque pays the heel strike and the
// walker walks on, at a steady step.
TEST(OdeWalker, AnkleTorqueKeepsItWalking) {
  OdeWalkerParameters p;
  p.ankle_torque_nm = 0.1;
  OdeWalkerRun r = run_ode_walker(p, 6.0);
  EXPECT_FALSE(r.fell);
  EXPECT_FALSE(r.stopped);
  EXPECT_GT(r.walked_m, 1.8);  // 0.3 m/s and more
  ASSERT_GT(r.strikes.size(), 20u);
  double lo = 10, hi = 0;
  for (std::size_t i = r.strikes.size() - 10; i < r.strikes.size(); ++i) {
    lo = std::fmin(lo, r.strikes[i].opening_rad);
    hi = std::fmax(hi, r.strikes[i].opening_rad);
  }
  std::printf("ODE walker, tau 0.1 N m: %.2f m in %.1f s, %zu steps, last openings %.3f-%.3f rad\n", r.walked_m,
              r.duration_s, r.strikes.size(), lo, hi);
  EXPECT_LT(hi - lo, 0.02);
}

// Eq. 7.17: the energy the stance ankle's torque gives is tau times the
// angle swept; eq. 7.19: above F_s d_b cos(theta) the foot plane flips
// over its heel, and the faster the leg turns, the smaller F_s.
TEST(OdeWalker, AnkleTorqueWorkIsEq717AndTheFootFlipsBeyondEq719) {
  for (double tau : {-0.1, -0.05, 0.05, 0.1}) {
    OdeWalkerParameters p;
    p.ankle_torque_nm = tau;
    AnkleWork a = ankle_torque_work(p, -0.2, 0.2, 2.0);
    ASSERT_TRUE(a.reached) << tau;
    EXPECT_NEAR(a.energy_change_j, a.torque_work_j, 0.1 * std::fabs(a.torque_work_j)) << tau;
    EXPECT_LT(a.largest_foot_tilt_rad, 0.05) << tau;  // flat (measured under 0.005)
  }
  OdeWalkerParameters p;
  p.ankle_torque_nm = 0.2;
  // Eq. 7.19 with the 1.32 kg above the stance foot on l = 0.2 m, d_b =
  // 20 mm, at theta = 0.2 rad: 0.237 N m at 1.5 rad/s, 0.185 N m at 3.5.
  AnkleWork slow = ankle_torque_work(p, -0.2, 0.2, 1.5);
  AnkleWork fast = ankle_torque_work(p, -0.2, 0.2, 3.5);
  std::printf("tau 0.2 N m: foot tilt %.3f rad at 1.5 rad/s, %.3f rad at 3.5 rad/s\n", slow.largest_foot_tilt_rad,
              fast.largest_foot_tilt_rad);
  EXPECT_LT(slow.largest_foot_tilt_rad, 0.05);
  EXPECT_GT(fast.largest_foot_tilt_rad, 0.2);  // on its heel: the energy is no longer tau times the angle
}

}  // namespace
