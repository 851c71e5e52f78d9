// The biped in the frontal plane (thesis 8.1, fig. 8.1, 8.2): the mass m at
// the hip on a stance leg of length l, the legs a fixed angle alpha apart;
// the swing leg is shortened for the period T, then re-extended while the
// stance leg shortens: the heel strike.
//
//  - Flight (8.1.1): an inverted pendulum, beta the stance leg's angle with
//    the ground, from beta0 = (pi - alpha)/2 with speed v for T seconds.
//    Eq. 8.1 prints l beta'' = g cos beta; the pendulum that decelerates
//    and swings back, as the text describes, is l beta'' = -g cos beta.
//    Integrated with RK4 to beta_hs(E) (fig. 8.3).
//  - Heel strike (8.1.2): E_hs+ = m g l cos(alpha/2) + (E - m g l sin beta_hs) cos^2 alpha (eq. 8.5).
//  - Steady state (8.2): E_hs+ = E gives
//      E(beta_hs) = m g l (cos(alpha/2) - sin beta_hs cos^2 alpha) / sin^2 alpha,
//    eq. 8.7 solved for E (the printed 8.7 multiplies by sin^2 alpha where
//    8.5 and 8.6 divide). The working point: where it meets beta_hs(E)
//    (fig. 8.4).
//  - Steps (8.3, 8.4.1, fig. 8.5): flight and heel strike in turn from rest;
//    a delayed heel strike (beta still above beta0 at T: the leg reaches
//    the ground only when beta comes back to beta0, so no potential is
//    gained, only the impact's loss) and a premature one (the shortened
//    swing leg of length l_f touches first) as 8.3.1 describes.
#pragma once
#include <vector>

namespace host {
namespace analysis {

struct FrontalParameters {
  double mass_kg = 1.0;
  double leg_m = 0.2;      // l = l_s
  double period_s = 0.1;   // T
  double opening_rad = 0.7853981633974483;  // alpha = pi/4
  double swing_leg_m = 0.18;  // l_f: the shortened swing leg (foot clearance 20 mm)
};

double frontal_beta0(const FrontalParameters& p);
// The energy of eq. 8.2 for an initial speed v (m/s) at beta0.
double frontal_energy(const FrontalParameters& p, double speed_mps);
// Fig. 8.3: beta after the period T, from beta0 with the energy E (J).
double flight_heel_strike_angle(const FrontalParameters& p, double energy_j);
// Eq. 8.5.
double heel_strike_energy(const FrontalParameters& p, double energy_j, double beta_hs);
// Eq. 8.7 (solved for E).
double steady_state_energy(const FrontalParameters& p, double beta_hs);

struct WorkingPoint {
  bool found;
  double energy_j;
  double beta_hs_rad;
};
// Fig. 8.4: the intersection of the flight map with eq. 8.7 (bisection on E
// between the energy at rest and the one that reaches the vertical).
WorkingPoint working_point(const FrontalParameters& p);

// Fig. 8.5: `steps` flights and heel strikes from rest (v = 0 at beta0).
struct FrontalStep {
  double energy_j;        // at the start of the flight
  double beta_hs_rad;     // at the heel strike
  double duration_s;      // T, or longer for a delayed strike, shorter for a premature one
  char kind;              // 'n' normal, 'd' delayed, 'p' premature
};
struct FrontalTrace {
  std::vector<FrontalStep> steps;
  std::vector<double> time_s, beta_rad;  // the stance angle over all steps, every 1 ms
};
FrontalTrace simulate_frontal(const FrontalParameters& p, int steps, double start_speed_mps = 0);

}  // namespace analysis
}  // namespace host
