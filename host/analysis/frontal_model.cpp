#include "host/analysis/frontal_model.hpp"

#include <cmath>

#include "host/analysis/simplest_walker.hpp"

namespace host {
namespace analysis {

namespace {

constexpr double kDt = 1e-5;
constexpr double kPi = 3.14159265358979323846;

struct State {
  double beta, rate;  // rad, rad/s
};

// One RK4 step of l beta'' = -g cos beta.
State rk4(const State& s, double g_l, double dt) {
  auto acc = [g_l](double b) { return -g_l * std::cos(b); };
  const double k1b = s.rate, k1r = acc(s.beta);
  const double k2b = s.rate + 0.5 * dt * k1r, k2r = acc(s.beta + 0.5 * dt * k1b);
  const double k3b = s.rate + 0.5 * dt * k2r, k3r = acc(s.beta + 0.5 * dt * k2b);
  const double k4b = s.rate + dt * k3r, k4r = acc(s.beta + dt * k3b);
  return {s.beta + dt / 6 * (k1b + 2 * k2b + 2 * k3b + k4b), s.rate + dt / 6 * (k1r + 2 * k2r + 2 * k3r + k4r)};
}

double rate_from_energy(const FrontalParameters& p, double energy_j) {
  const double kinetic = energy_j - p.mass_kg * kGravity * p.leg_m * std::sin(frontal_beta0(p));
  return kinetic > 0 ? std::sqrt(2 * kinetic / p.mass_kg) / p.leg_m : 0.0;
}

// The stance angle at which the shortened swing leg touches the ground: the
// hip at l sin beta, the swing leg alpha from the stance leg, so at
// pi - alpha - beta with the ground on the other side.
double premature_angle(const FrontalParameters& p) {
  double lo = 0, hi = frontal_beta0(p);  // l sin b - l_f sin(b + alpha) changes sign in here
  for (int i = 0; i < 60; ++i) {
    const double b = (lo + hi) / 2;
    (p.leg_m * std::sin(b) > p.swing_leg_m * std::sin(b + p.opening_rad) ? hi : lo) = b;
  }
  return (lo + hi) / 2;
}

}  // namespace

double frontal_beta0(const FrontalParameters& p) { return (kPi - p.opening_rad) / 2; }

double frontal_energy(const FrontalParameters& p, double speed_mps) {
  return p.mass_kg * kGravity * p.leg_m * std::cos(p.opening_rad / 2) + 0.5 * p.mass_kg * speed_mps * speed_mps;
}

double flight_heel_strike_angle(const FrontalParameters& p, double energy_j) {
  State s{frontal_beta0(p), rate_from_energy(p, energy_j)};
  const double g_l = kGravity / p.leg_m;
  const int n = static_cast<int>(std::lround(p.period_s / kDt));
  for (int i = 0; i < n; ++i) s = rk4(s, g_l, kDt);
  return s.beta;
}

double heel_strike_energy(const FrontalParameters& p, double energy_j, double beta_hs) {
  const double mgl = p.mass_kg * kGravity * p.leg_m;
  const double c = std::cos(p.opening_rad);
  return mgl * std::cos(p.opening_rad / 2) + (energy_j - mgl * std::sin(beta_hs)) * c * c;  // eq. 8.5
}

double steady_state_energy(const FrontalParameters& p, double beta_hs) {
  const double mgl = p.mass_kg * kGravity * p.leg_m;
  const double c = std::cos(p.opening_rad), s = std::sin(p.opening_rad);
  return mgl * (std::cos(p.opening_rad / 2) - std::sin(beta_hs) * c * c) / (s * s);  // eq. 8.7 for E
}

WorkingPoint working_point(const FrontalParameters& p) {
  // f(E) = E - E_ss(beta_hs(E)): negative at rest (the strike pumps energy
  // in), positive once the flight nears the vertical.
  const double e_rest = frontal_energy(p, 0);
  const double e_top = p.mass_kg * kGravity * p.leg_m;  // enough to reach beta = pi/2
  auto f = [&](double e) { return e - steady_state_energy(p, flight_heel_strike_angle(p, e)); };
  double lo = e_rest, hi = e_top;
  if (!(f(lo) < 0 && f(hi) > 0)) return {false, 0, 0};
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (f(mid) < 0 ? lo : hi) = mid;
  }
  const double e = (lo + hi) / 2;
  return {true, e, flight_heel_strike_angle(p, e)};
}

FrontalTrace simulate_frontal(const FrontalParameters& p, int steps, double start_speed_mps) {
  FrontalTrace trace;
  const double g_l = kGravity / p.leg_m, beta0 = frontal_beta0(p), beta_low = premature_angle(p);
  const double mgl = p.mass_kg * kGravity * p.leg_m;
  double energy = frontal_energy(p, start_speed_mps);
  double clock = 0, next_sample = 0;
  for (int n = 0; n < steps; ++n) {
    State s{beta0, rate_from_energy(p, energy)};
    FrontalStep step{energy, 0, 0, 'n'};
    double t = 0;
    for (;;) {
      if (clock + t >= next_sample) {
        trace.time_s.push_back(clock + t);
        trace.beta_rad.push_back(s.beta);
        next_sample += 1e-3;
      }
      if (s.beta <= beta_low && s.rate < 0) {  // premature: the short leg lands
        step.kind = 'p';
        break;
      }
      if (t >= p.period_s) {
        if (s.beta <= beta0) break;  // the re-extended leg reaches the ground
        step.kind = 'd';             // delayed: wait for beta to come back to beta0
        if (s.rate < 0 && s.beta - beta0 < std::fabs(s.rate) * kDt) break;
      }
      s = rk4(s, g_l, kDt);
      t += kDt;
    }
    step.beta_hs_rad = s.beta;
    step.duration_s = t;
    const double c = std::cos(p.opening_rad);
    const double kinetic = 0.5 * p.mass_kg * p.leg_m * p.leg_m * s.rate * s.rate;
    if (step.kind == 'n') {
      energy = heel_strike_energy(p, energy, s.beta);  // eq. 8.5
    } else {
      // Landing where it is: its height stays (the premature strike lands on
      // the short leg, which then extends; the delayed one at beta0), the
      // kinetic energy is cut by cos^2 alpha; then the new stance leg lifts
      // the mass to the full-length height as in 8.5.
      energy = mgl * std::cos(p.opening_rad / 2) + kinetic * c * c;
    }
    trace.steps.push_back(step);
    clock += t;
  }
  return trace;
}

}  // namespace analysis
}  // namespace host
