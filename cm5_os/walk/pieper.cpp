#include "pieper.hpp"

#include "kin_math.hpp"

namespace walk {

template <typename Real>
bool knee_from_distance(Real distance, const LegGeometry& g, Real& knee) {
  const Real a = Real(g.thigh), b = Real(g.knee_link), c = Real(g.shank);
  // D^2 = a^2+b^2+c^2 + 2b(a+c) cos h + 2ac cos 2h, h the half bend.
  const Real qa = 4 * a * c, qb = 2 * b * (a + c);
  const Real qc = a * a + b * b + c * c - 2 * a * c - distance * distance;
  const Real disc = qb * qb - 4 * qa * qc;
  if (disc < 0) return false;
  Real cos_half = (-qb + km::sqrt(disc)) / (2 * qa);  // the acceptable candidate
  // A stretched leg computed in float may land a rounding error above 1.
  const Real slack = Real(sizeof(Real) == sizeof(float) ? 1e-5 : 1e-12);
  if (cos_half > 1 + slack || cos_half < -1) return false;
  cos_half = km::clamp(cos_half, Real(-1), Real(1));
  knee = 2 * km::acos(cos_half);
  return true;
}

template <typename Real>
IkStatus pieper_leg(Side side, const Pose<Real>& foot, Real q[kLegJoints], const LegGeometry& g) {
  const Real s = side == Side::kLeft ? Real(1) : Real(-1);
  const Real h = Real(g.ankle_height);
  // The ankle (the intersection of its two axes) and the hip point
  // (the intersection of the three hip axes), pelvis frame.
  Real ankle[3], hip_minus_ankle[3];
  for (uint8_t i = 0; i < 3; ++i) ankle[i] = foot.p[i] + foot.R[i][2] * h;
  hip_minus_ankle[0] = -ankle[0];
  hip_minus_ankle[1] = s * Real(g.hip_half_width) - ankle[1];
  hip_minus_ankle[2] = -ankle[2];
  // r: the hip seen from the ankle, in the foot frame (L of eq. 6.28 from
  // the other end).
  Real r[3];
  for (uint8_t i = 0; i < 3; ++i)
    r[i] = foot.R[0][i] * hip_minus_ankle[0] + foot.R[1][i] * hip_minus_ankle[1] + foot.R[2][i] * hip_minus_ankle[2];
  const Real distance = km::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  Real knee;
  if (!knee_from_distance(distance, g, knee)) return IkStatus::kUnreachable;

  // The hip in the lower shank's frame lies in its x-z plane at angle beta.
  const Real half = knee / 2;
  const Real a = Real(g.thigh), b = Real(g.knee_link), c = Real(g.shank);
  const Real sx = -a * km::sin(knee) - b * km::sin(half);
  const Real sz = a * km::cos(knee) + b * km::cos(half) + c;
  const Real beta = km::atan2(sx, sz);
  // r = D (sin(beta - pitch), cos(beta - pitch) sin roll, cos(beta - pitch)
  // cos roll): two branches, roll and roll + pi (as eq. 6.33-6.34 pick theirs
  // by a sign). The acceptable one keeps the ankle roll within +-90 degrees
  // (the servo's range is +-60): with the knee bent far, the hip may come
  // below the ankle in the foot frame (r_z < 0) and cos(beta - pitch) < 0.
  const bool hip_above = r[2] >= 0;
  const Real ankle_roll = hip_above ? km::atan2(r[1], r[2]) : km::atan2(-r[1], -r[2]);
  const Real lateral = km::sqrt(r[1] * r[1] + r[2] * r[2]);
  Real ankle_pitch = beta - km::atan2(r[0], hip_above ? lateral : -lateral);
  if (ankle_pitch > Real(km::kPi)) ankle_pitch -= Real(2 * km::kPi);
  if (ankle_pitch < Real(-km::kPi)) ankle_pitch += Real(2 * km::kPi);

  // What remains for the hip: M = R_foot Rx(-roll) Ry(-(knee + pitch)) =
  // Rz(yaw) Rx(hip roll) Ry(hip pitch) (eq. 6.30-6.34).
  const Real cr = km::cos(ankle_roll), sr = km::sin(ankle_roll);
  const Real t = knee + ankle_pitch;
  const Real cp = km::cos(t), sp = km::sin(t);
  Real m[3][3];
  for (uint8_t i = 0; i < 3; ++i) {
    // Columns of R Rx(-roll): x, y cr + z sr... with Rx(-roll) = [1 0 0; 0 cr sr; 0 -sr cr].
    const Real x = foot.R[i][0];
    const Real y = foot.R[i][1] * cr - foot.R[i][2] * sr;
    const Real z = foot.R[i][1] * sr + foot.R[i][2] * cr;
    // Then Ry(-t) = [cp 0 -sp; 0 1 0; sp 0 cp].
    m[i][0] = x * cp + z * sp;
    m[i][1] = y;
    m[i][2] = -x * sp + z * cp;
  }
  q[kHipYaw] = km::atan2(-m[0][1], m[1][1]);
  q[kHipRoll] = km::atan2(m[2][1], km::sqrt(m[0][1] * m[0][1] + m[1][1] * m[1][1]));
  q[kHipPitch] = km::atan2(-m[2][0], m[2][2]);
  q[kKnee] = knee;
  q[kAnklePitch] = ankle_pitch;
  q[kAnkleRoll] = ankle_roll;
  return IkStatus::kOk;
}

template bool knee_from_distance<float>(float, const LegGeometry&, float&);
template bool knee_from_distance<double>(double, const LegGeometry&, double&);
template IkStatus pieper_leg<float>(Side, const Pose<float>&, float*, const LegGeometry&);
template IkStatus pieper_leg<double>(Side, const Pose<double>&, double*, const LegGeometry&);
// fixed.hpp: the ATmega128 without float
template bool knee_from_distance<Fixed>(Fixed, const LegGeometry&, Fixed&);
template IkStatus pieper_leg<Fixed>(Side, const Pose<Fixed>&, Fixed*, const LegGeometry&);

}  // namespace walk
