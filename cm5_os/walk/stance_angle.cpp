#include "stance_angle.hpp"

#include "kin_math.hpp"

namespace walk {

template <typename Real>
StanceAngles<Real> stance_angles(Side side, const Real servos[kLegServos], const LegGeometry& g) {
  Pose<Real> sole;
  leg_fk_servos(side, servos, sole, g);
  // The hip point in the pelvis frame, then in the sole's: R^T (hip - p).
  const Real hip[3] = {0, Real(side == Side::kLeft ? g.hip_half_width : -g.hip_half_width), 0};
  Real d[3], v[3];
  for (uint8_t i = 0; i < 3; ++i) d[i] = hip[i] - sole.p[i];
  for (uint8_t c = 0; c < 3; ++c) v[c] = sole.R[0][c] * d[0] + sole.R[1][c] * d[1] + sole.R[2][c] * d[2];
  StanceAngles<Real> a;
  a.sagittal = km::atan2(v[0], v[2]);
  a.frontal = km::atan2(v[1], v[2]);
  return a;
}

template <typename Real>
StanceAngles<Real> stance_angles_upright(Side side, const Real servos[kLegServos], Real trunk_pitch, Real trunk_roll,
                                         const LegGeometry& g) {
  Pose<Real> sole;
  leg_fk_servos(side, servos, sole, g);
  const Real d[3] = {-sole.p[0], Real(side == Side::kLeft ? g.hip_half_width : -g.hip_half_width) - sole.p[1],
                     -sole.p[2]};
  // World = R_y(pitch) R_x(roll) pelvis (the heading left out).
  const Real cr = km::cos(trunk_roll), sr = km::sin(trunk_roll), cp = km::cos(trunk_pitch), sp = km::sin(trunk_pitch);
  const Real y = cr * d[1] - sr * d[2], z1 = sr * d[1] + cr * d[2];
  const Real x = cp * d[0] + sp * z1, z = -sp * d[0] + cp * z1;
  StanceAngles<Real> a;
  a.sagittal = km::atan2(x, z);
  a.frontal = km::atan2(y, z);
  return a;
}

#define WALK_STANCE_INSTANTIATE(Real)                                                               \
  template StanceAngles<Real> stance_angles<Real>(Side, const Real*, const LegGeometry&);           \
  template StanceAngles<Real> stance_angles_upright<Real>(Side, const Real*, Real, Real, const LegGeometry&);
WALK_STANCE_INSTANTIATE(float)
WALK_STANCE_INSTANTIATE(double)

}  // namespace walk
