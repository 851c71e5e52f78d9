#include "host/analysis/simplest_walker.hpp"

#include <cmath>

namespace host {
namespace analysis {

double ramp_drop_printed(const WalkerParameters& p) {
  return 2 * p.leg_m * std::cos(p.opening_rad / 2) * std::sin(p.slope_rad);  // eq. 7.20 as printed
}

double ramp_drop(const WalkerParameters& p) {
  return 2 * p.leg_m * std::sin(p.opening_rad / 2) * std::sin(p.slope_rad);  // the step's chord times sin gamma
}

double ramp_steady_energy(const WalkerParameters& p, bool printed) {
  // Eq. 7.22-7.24: (E0 + m g dh) cos^2 alpha = E0.
  const double gain = p.mass_kg * kGravity * (printed ? ramp_drop_printed(p) : ramp_drop(p));
  const double c2 = std::cos(p.opening_rad) * std::cos(p.opening_rad);
  return gain * c2 / (1 - c2);
}

bool ramp_condition(const WalkerParameters& p, bool printed) {
  // Eq. 7.26: E0 > m g l (1 - cos(alpha/2 - gamma)), the rise to the vertical.
  return ramp_steady_energy(p, printed) > p.mass_kg * kGravity * p.leg_m * (1 - std::cos(p.opening_rad / 2 - p.slope_rad));
}

double ramp_threshold_slope(double opening_rad, bool printed) {
  WalkerParameters p;
  p.opening_rad = opening_rad;
  double lo = 0, hi = opening_rad / 2;  // steeper than alpha/2 it falls forward
  for (int i = 0; i < 80; ++i) {
    p.slope_rad = (lo + hi) / 2;
    (ramp_condition(p, printed) ? hi : lo) = p.slope_rad;
  }
  return (lo + hi) / 2;
}

StepResult simulate_step(const WalkerParameters& p, double kinetic_j) {
  const double g_l = kGravity / p.leg_m, half = p.opening_rad / 2;
  // phi from the vertical, positive forward. The step starts with the new
  // stance leg behind the vertical by alpha/2 - gamma and ends when the
  // swing leg touches the ramp, alpha/2 + gamma in front.
  double phi = -(half - p.slope_rad);
  const double phi_end = half + p.slope_rad;
  double omega = std::sqrt(2 * kinetic_j / p.mass_kg) / p.leg_m;
  const double dt = 1e-5;
  auto energy = [&](double a, double w) {
    return 0.5 * p.mass_kg * p.leg_m * p.leg_m * w * w + p.mass_kg * kGravity * p.leg_m * std::cos(a);
  };
  const double e0 = energy(phi, omega);
  StepResult r{false, 0, 0, 0, 0};
  for (double t = 0; t < 20; t += dt) {
    // RK4 on (phi, omega), phi'' = g/l sin phi.
    const double k1p = omega, k1w = g_l * std::sin(phi);
    const double k2p = omega + 0.5 * dt * k1w, k2w = g_l * std::sin(phi + 0.5 * dt * k1p);
    const double k3p = omega + 0.5 * dt * k2w, k3w = g_l * std::sin(phi + 0.5 * dt * k2p);
    const double k4p = omega + dt * k3w, k4w = g_l * std::sin(phi + dt * k3p);
    const double next_phi = phi + dt / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
    const double next_omega = omega + dt / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
    if (next_omega < 0 && next_phi < 0) {  // stopped short of the vertical: falls back
      r.duration_s = t;
      return r;
    }
    if (next_phi >= phi_end) {
      // The strike lands inside this step: back up linearly to phi_end.
      const double f = (phi_end - phi) / (next_phi - phi);
      omega += f * (next_omega - omega);
      phi = phi_end;
      r.duration_s = t + f * dt;
      break;
    }
    phi = next_phi;
    omega = next_omega;
  }
  r.completed = true;
  r.kinetic_before = 0.5 * p.mass_kg * p.leg_m * p.leg_m * omega * omega;
  r.energy_drift_j = std::fabs(energy(phi, omega) - e0);  // the swing conserves energy
  // Eq. 7.6: the component of the velocity along the new leg is lost.
  const double omega_after = omega * std::cos(p.opening_rad);
  r.kinetic_after = 0.5 * p.mass_kg * p.leg_m * p.leg_m * omega_after * omega_after;
  return r;
}

std::vector<double> simulate_walk(const WalkerParameters& p, double kinetic_j, int steps) {
  std::vector<double> energies;
  for (int n = 0; n < steps; ++n) {
    StepResult r = simulate_step(p, kinetic_j);
    if (!r.completed) break;
    kinetic_j = r.kinetic_after;
    energies.push_back(kinetic_j);
  }
  return energies;
}

}  // namespace analysis
}  // namespace host
