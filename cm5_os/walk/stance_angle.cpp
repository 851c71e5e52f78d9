#include "stance_angle.hpp"

#include "kin_math.hpp"
#include "pik.hpp"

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

namespace {

// The hip-to-ankle line's angle off the thigh's at a bend of the two knee
// servos, in the leg's sagittal plane: the three links' sum.
template <typename Real>
Real line_angle(Real upper_knee, Real lower_knee, const LegGeometry& g) {
  const Real a = Real(g.thigh), b = Real(g.knee_link), c = Real(g.shank);
  const Real x = b * km::sin(upper_knee) + c * km::sin(upper_knee + lower_knee);
  const Real z = a + b * km::cos(upper_knee) + c * km::cos(upper_knee + lower_knee);
  return km::atan2(x, z);
}

}  // namespace

template <typename Real>
StanceKinematics<Real> stance_kinematics(Real crouch, const LegGeometry& g) {
  // PIK's leg pitch is the thigh's angle + the shortening s (pik.hpp).
  const Real h = Real(0.01);
  const Real at = line_angle(crouch, crouch, g) - crouch;
  const Real deeper = line_angle(crouch + h, crouch + h, g) - (crouch + h);
  const Real shallower = line_angle(crouch - h, crouch - h, g) - (crouch - h);
  const Real split = line_angle(crouch + h, crouch - h, g) - line_angle(crouch - h, crouch + h, g);
  const Real length = pik_leg_length(crouch, g), r = Real(g.ankle_height) / length;
  StanceKinematics<Real> k;
  k.shortening = crouch;
  k.line_offset = at;
  k.line_slope = (deeper - shallower) / (2 * h);
  k.knee_split = split / (2 * h);
  k.sole_share = r / (1 + r);
  // atan2(r sin u, 1 + r cos u) = sum (-1)^(n+1) r^n sin(nu) / n: its u^3
  // coefficient is -r (1 - r) / (6 (1 + r)^3).
  k.sole_cubic = r * (1 - r) / (6 * (1 + r) * (1 + r) * (1 + r));
  // u = leg pitch + offset + slope (s - s0) + split (k1 - k2) / 2 - sole
  // pitch, with s = (k1 + k2) / 2, leg pitch = hip + s, sole pitch = hip +
  // k1 + k2 + ankle.
  k.line_share = 1 - k.sole_share;
  k.u0 = k.line_offset - k.line_slope * crouch;
  k.upper_knee = (k.line_slope - 1) / 2 + k.knee_split / 2;
  k.lower_knee = (k.line_slope - 1) / 2 - k.knee_split / 2;
  return k;
}

namespace {

// The hip-from-sole line in the frame of the leg's hip yaw and roll, as
// angles: theta (sagittal) and the PIK values it came from.
template <typename Real>
struct LegLine {
  Real theta_sole;  // the sagittal angle relative to the sole (the sole frame's)
  Real sole_pitch;  // the sole's pitch relative to the pelvis (PIK foot pitch)
  Real ankle_roll;  // the sole's roll relative to the leg (the ankle roll)
};

template <typename Real>
LegLine<Real> leg_line(const Real q[kLegServos], const StanceKinematics<Real>& k) {
  LegLine<Real> l;
  l.sole_pitch = q[2] + q[3] + q[4] + q[5];
  l.ankle_roll = q[6];
  // The hip-to-ankle line's angle, less the sole's: u; then the 35 mm to
  // the sole takes (1 - w) u of it, and the cubic term (under 2 mrad below
  // |u| = 0.5, but without it the 0.45 m/s walk of seed 1 falls at 53 s).
  const Real u = k.u0 + k.upper_knee * q[3] + k.lower_knee * q[4] - q[5];
  l.theta_sole = u * (k.line_share + k.sole_cubic * u * u);
  return l;
}

}  // namespace

template <typename Real>
StanceAngles<Real> stance_angles_pik(const Real servos[kLegServos], const StanceKinematics<Real>& k) {
  const LegLine<Real> l = leg_line(servos, k);
  const Real w = k.sole_share, ar = l.ankle_roll;
  StanceAngles<Real> a;
  // The ankle roll tilts the sole's z off the leg's plane: cos(ar) of the
  // leg's height.
  a.sagittal = l.theta_sole * (1 + (1 - w) * Real(0.5) * ar * ar);
  a.frontal = (1 - w) * ar;
  return a;
}

template <typename Real>
StanceAngles<Real> stance_angles_pik_upright(const Real servos[kLegServos], Real trunk_pitch, Real trunk_roll,
                                             const StanceKinematics<Real>& k) {
  const LegLine<Real> l = leg_line(servos, k);
  const Real yaw = servos[0];
  // In the pelvis frame: the hip roll turns the line, the ankle roll adds
  // its share w; the hip yaw then turns sagittal and frontal into each
  // other (to first order: its cos is within 1.5 mrad of 1 for the walk's
  // turns).
  const Real theta = l.theta_sole + l.sole_pitch;
  const Real beta = -(servos[1] + k.sole_share * l.ankle_roll);
  const Real x = theta - yaw * beta;
  StanceAngles<Real> a;
  a.sagittal = x + trunk_pitch;  // World = R_y(pitch) R_x(roll) pelvis.
  // The pitch tilts the frontal plane's vertical: tan(beta) cos(x) /
  // cos(x + pitch), to first order.
  a.frontal = (beta + yaw * theta - trunk_roll) * (1 + trunk_pitch * x);
  return a;
}

#define WALK_STANCE_INSTANTIATE(Real)                                                               \
  template StanceAngles<Real> stance_angles<Real>(Side, const Real*, const LegGeometry&);           \
  template StanceAngles<Real> stance_angles_upright<Real>(Side, const Real*, Real, Real, const LegGeometry&);   \
  template StanceKinematics<Real> stance_kinematics<Real>(Real, const LegGeometry&);                         \
  template StanceAngles<Real> stance_angles_pik<Real>(const Real*, const StanceKinematics<Real>&);           \
  template StanceAngles<Real> stance_angles_pik_upright<Real>(const Real*, Real, Real, const StanceKinematics<Real>&);
WALK_STANCE_INSTANTIATE(float)
WALK_STANCE_INSTANTIATE(double)
// The engine in Fix16 (fix16.hpp) takes its constants in Q3.28.
template StanceKinematics<Fixed> stance_kinematics<Fixed>(Fixed, const LegGeometry&);
template StanceAngles<Fix16> stance_angles_pik<Fix16>(const Fix16*, const StanceKinematics<Fix16>&);
template StanceAngles<Fix16> stance_angles_pik_upright<Fix16>(const Fix16*, Fix16, Fix16, const StanceKinematics<Fix16>&);

}  // namespace walk
