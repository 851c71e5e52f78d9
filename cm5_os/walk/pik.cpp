#include "pik.hpp"

#include "kin_math.hpp"

namespace walk {

// Rows: eq. 6.2 (R/L hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle
// roll); columns: eq. 6.3 (SwingLegLength, StanceLegLength, FrontalCOMShift,
// LateralCOMShift, FrontalStepLength, LateralStepLength, BodyRotation,
// TorsoAngle).
const int8_t kPikConversion[kPikJoints][kPikParameters] = {
    {0, 0, 0, 0, 0, 0, -1, 0},  {0, 0, 0, 0, 0, 0, 1, 0},  {0, 0, 1, 0, 0, 0, 0, 0},
    {0, 0, -1, 0, 1, 0, 0, 0},  {0, 1, 0, 1, 0, 0, 0, -1}, {1, 0, 0, -1, 0, 1, 0, 1},
    {0, 2, 0, 0, 0, 0, 0, 0},   {2, 0, 0, 0, 0, 0, 0, 0},  {0, -1, 0, 1, 0, 0, 0, 0},
    {-1, 0, 0, -1, 0, 1, 0, 0}, {0, 0, -1, 0, 0, 0, 0, 0}, {0, 0, 1, 0, 1, 0, 0, 0},
};

template <typename Real>
void pik_to_joints(const LegPik<Real>& p, Real q[kLegJoints]) {
  // Shortening: hip pitch -l, knee 2l, ankle pitch -l keeps the foot's pitch
  // (the sum of the pitches) and, for equal thigh and shank, its place under
  // the hip (eq. 6.4). The leg angles add to the hip and come off the ankle,
  // so the foot angles stay what they are asked to be.
  q[kHipYaw] = p.hip_yaw;
  q[kHipRoll] = p.leg_roll;
  q[kHipPitch] = p.leg_pitch - p.shortening;
  q[kKnee] = 2 * p.shortening;
  q[kAnklePitch] = p.foot_pitch - p.leg_pitch - p.shortening;
  q[kAnkleRoll] = p.foot_roll - p.leg_roll;
}

template <typename Real>
void joints_to_pik(const Real q[kLegJoints], LegPik<Real>& p) {
  p.hip_yaw = q[kHipYaw];
  p.leg_roll = q[kHipRoll];
  p.shortening = q[kKnee] / 2;
  p.leg_pitch = q[kHipPitch] + p.shortening;
  p.foot_pitch = q[kHipPitch] + q[kKnee] + q[kAnklePitch];
  p.foot_roll = q[kHipRoll] + q[kAnkleRoll];
}

template <typename Real>
Real pik_leg_length(Real shortening, const LegGeometry& g) {
  const Real a = Real(g.thigh), b = Real(g.knee_link), c = Real(g.shank);
  const Real d2 = a * a + b * b + c * c + 2 * b * (a + c) * km::cos(shortening) + 2 * a * c * km::cos(2 * shortening);
  return km::sqrt(d2);
}

template <typename Real>
void pik_eq65(const Real parameters[kPikParameters], const Real s0[kPikJoints], Real joints[kPikJoints]) {
  for (uint8_t i = 0; i < kPikJoints; ++i) {
    Real v = s0[i];
    for (uint8_t j = 0; j < kPikParameters; ++j) v += Real(kPikConversion[i][j]) * parameters[j];
    joints[i] = v;
  }
}

#define WALK_PIK_INSTANTIATE(Real)                                                \
  template void pik_to_joints<Real>(const LegPik<Real>&, Real*);                  \
  template void joints_to_pik<Real>(const Real*, LegPik<Real>&);                  \
  template Real pik_leg_length<Real>(Real, const LegGeometry&);                   \
  template void pik_eq65<Real>(const Real*, const Real*, Real*);
WALK_PIK_INSTANTIATE(float)
WALK_PIK_INSTANTIATE(double)
WALK_PIK_INSTANTIATE(Fixed)  // fixed.hpp: the ATmega128 without float

}  // namespace walk
