// The simplest walker of thesis 5.1 (fig. 5.1): a point mass m on two
// massless legs of length l, a point foot, no knee. In the sagittal plane
// the stance leg is an inverted pendulum (phi from the vertical,
// phi'' = g/l sin phi, the slope's normal as the vertical's reference), and
// a heel strike at the legs' opening angle alpha swaps the legs and keeps
// only the velocity's component along the new path (eq. 7.6):
//   v+ = v- cos alpha,  E_k+ = E_k- cos^2 alpha  (7.6-7.8),  alpha = pi - 2 beta_hs (7.9).
//
// Passive walking down a ramp of slope gamma (7.4.3): each step the mass
// drops by dh and gains m g dh; the steady state E0 (7.24) and the
// condition that E0 carries it over the top (7.26, 7.27). The thesis writes
// dh = 2 l cos(alpha/2) sin gamma (7.20); the drop between the two contact
// points 2 l sin(alpha/2) apart is 2 l sin(alpha/2) sin gamma (McGeer's
// rimless wheel), and the simulation here agrees with sin, not cos
// (docs/walking_models.md). Both are given.
#pragma once
#include <vector>

namespace host {
namespace analysis {

constexpr double kGravity = 9.81;

struct WalkerParameters {
  double mass_kg = 1.0;
  double leg_m = 0.2;
  double opening_rad = 0.6;  // alpha: the angle between the legs at heel strike
  double slope_rad = 0.0;    // gamma: down the direction of walking
};

// Eq. 7.20 as printed and as the geometry gives it.
double ramp_drop_printed(const WalkerParameters& p);
double ramp_drop(const WalkerParameters& p);
// Eq. 7.24: the steady-state kinetic energy at the start of a step.
double ramp_steady_energy(const WalkerParameters& p, bool printed);
// Eq. 7.27: whether the steady state clears the vertical (walks on).
bool ramp_condition(const WalkerParameters& p, bool printed);
// The smallest slope at which eq. 7.27 holds for an opening (bisection).
double ramp_threshold_slope(double opening_rad, bool printed);

// One step of the stance leg integrated (RK4, 1e-5 s), from just after a
// heel strike with kinetic energy `kinetic_j` to the next heel strike.
struct StepResult {
  bool completed;          // false: the mass fell back before the vertical
  double kinetic_before;   // J, just before the heel strike
  double kinetic_after;    // J, just after it (the next step's start)
  double duration_s;
  double energy_drift_j;   // change of the total energy over the swing (integration check)
};
StepResult simulate_step(const WalkerParameters& p, double kinetic_j);

// Steps from `kinetic_j` until one fails or `steps` are done: the kinetic
// energies after each heel strike.
std::vector<double> simulate_walk(const WalkerParameters& p, double kinetic_j, int steps);

}  // namespace analysis
}  // namespace host
