// The thesis's own simulator of 5.2.3 in ODE: the simplest walker of fig.
// 5.1 made "more realistic" by the three features the thesis lists:
//  - thigh and shank masses,
//  - a sliding knee (a prismatic joint along the leg) for foot clearance
//    and to lift the centre of mass,
//  - foot planes on ankle hinges with adjustable torques (7.4.2, fig. 7.4).
// Sagittal plane (ODE's Plane2D joint on every body: x forward, y up, the
// hinges about z), the hip mass on the inter-leg hinge, libode directly.
//
// The gait is the simplest walker's: the stance leg at full length, the
// swing leg shortened, swung to the opening angle alpha by the hip servo,
// re-extended when the hip has passed alpha/2 over the stance foot; its
// foot's contact is the heel strike and the legs swap. The stance ankle
// applies a constant torque tau: the energizer of eq. 7.17.
#pragma once
#include <vector>

namespace host {
namespace analysis {

struct OdeWalkerParameters {
  double hip_mass_kg = 1.0;
  double thigh_mass_kg = 0.1;
  double shank_mass_kg = 0.05;
  double foot_mass_kg = 0.02;
  double leg_m = 0.2;              // hip to sole at full length
  double clearance_m = 0.02;       // the swing leg's shortening
  double foot_back_m = 0.02;       // d_b: heel behind the ankle
  double foot_front_m = 0.04;      // d_f: toe in front of it
  double opening_rad = 0.5;        // alpha at heel strike
  double ankle_torque_nm = 0.0;    // tau on the stance foot (7.17), + pushes forward
  double start_speed_mps = 0.5;    // the hip's speed over the vertical stance leg
  double step_s = 2e-4;
};

struct OdeHeelStrike {
  double time_s;
  double opening_rad;      // the legs' angle at the strike
  double kinetic_before;   // J, the whole walker, just before the swing foot touches
  double kinetic_after;    // J, once the old stance foot has left the ground
};

struct OdeWalkerRun {
  bool fell;                        // the hip came below half the leg length
  bool stopped;                     // the hip went backwards: too little energy to clear the stance foot
  double walked_m;                  // the hip's forward travel
  double duration_s;
  std::vector<OdeHeelStrike> strikes;
  std::vector<double> time_s, hip_x, hip_y, energy_j, stance_angle_rad;  // every 5 ms
};

// Runs the walker for `duration_s` (stops early if it falls or stops).
OdeWalkerRun run_ode_walker(const OdeWalkerParameters& p, double duration_s);

// Eq. 7.17 in ODE: the walker on one foot, the swing leg held, the stance
// ankle's constant torque over the stance from `from_rad` to `to_rad`
// (stance angle from the vertical): the walker's energy change and the
// torque's work tau * (to - from).
struct AnkleWork {
  bool reached;
  double energy_change_j;
  double torque_work_j;
  double largest_foot_tilt_rad;  // the stance foot's: it flips over its heel above eq. 7.19's limit
};
AnkleWork ankle_torque_work(const OdeWalkerParameters& p, double from_rad, double to_rad, double start_rate_rad_s);

}  // namespace analysis
}  // namespace host
