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

template StanceAngles<float> stance_angles<float>(Side, const float*, const LegGeometry&);
template StanceAngles<double> stance_angles<double>(Side, const double*, const LegGeometry&);

}  // namespace walk
