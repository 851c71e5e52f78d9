#include "dh.hpp"

#include "kin_math.hpp"

namespace walk {

namespace {

constexpr double kMm = 0.001;
constexpr double kD = km::kDeg;

// Table 6.1 as printed, r and d in mm -> m, theta and alpha in degrees.
// Row 1 and row 14 are the dummy fixed joints of 6.2.2 (foot design); rows
// 2-7 carry the stance leg's joints (row 7 ends in the COM frame), rows
// 8-13 the swing leg's. The columns differ in the sign of the lateral
// offsets (rows 4, 7, 8, 11).
const DhRow kTable61Left[kTable61Rows] = {
    {35 * kMm, -90 * kD, 0, 90 * kD, true},
    {0, 90 * kD, 0, -90 * kD, false},
    {43 * kMm, 0, 96 * kMm, 90 * kD, false},
    {-10 * kMm, -90 * kD, 0, 90 * kD, false},
    {-111 * kMm, 90 * kD, 0, -90 * kD, false},
    {0, 90 * kD, 0, -90 * kD, false},
    {-65 * kMm, 0, 0, 180 * kD, false},
    {65 * kMm, 180 * kD, 0, 90 * kD, false},
    {0, -90 * kD, 0, -90 * kD, false},
    {111 * kMm, -90 * kD, 0, -90 * kD, false},
    {10 * kMm, -90 * kD, 96 * kMm, -90 * kD, false},
    {-43 * kMm, 0, 0, 90 * kD, false},
    {0, 90 * kD, 0, 90 * kD, false},
    {35 * kMm, 0, 0, 90 * kD, true},
};
const DhRow kTable61Right[kTable61Rows] = {
    {35 * kMm, -90 * kD, 0, 90 * kD, true},
    {0, 90 * kD, 0, -90 * kD, false},
    {43 * kMm, 0, 96 * kMm, 90 * kD, false},
    {10 * kMm, -90 * kD, 0, 90 * kD, false},
    {-111 * kMm, 90 * kD, 0, -90 * kD, false},
    {0, 90 * kD, 0, -90 * kD, false},
    {65 * kMm, 0, 0, 180 * kD, false},
    {-65 * kMm, 180 * kD, 0, 90 * kD, false},
    {0, -90 * kD, 0, -90 * kD, false},
    {111 * kMm, -90 * kD, 0, -90 * kD, false},
    {-10 * kMm, -90 * kD, 96 * kMm, -90 * kD, false},
    {-43 * kMm, 0, 0, 90 * kD, false},
    {0, 90 * kD, 0, 90 * kD, false},
    {35 * kMm, 0, 0, 90 * kD, true},
};

}  // namespace

template <typename Real>
void pose_identity(Pose<Real>& out) {
  for (uint8_t i = 0; i < 3; ++i) {
    for (uint8_t j = 0; j < 3; ++j) out.R[i][j] = i == j ? Real(1) : Real(0);
    out.p[i] = 0;
  }
}

template <typename Real>
void pose_compose(const Pose<Real>& a, const Pose<Real>& b, Pose<Real>& out) {
  for (uint8_t i = 0; i < 3; ++i) {
    for (uint8_t j = 0; j < 3; ++j)
      out.R[i][j] = a.R[i][0] * b.R[0][j] + a.R[i][1] * b.R[1][j] + a.R[i][2] * b.R[2][j];
    out.p[i] = a.R[i][0] * b.p[0] + a.R[i][1] * b.p[1] + a.R[i][2] * b.p[2] + a.p[i];
  }
}

template <typename Real>
void dh_transform(const DhRow& row, Real q, Pose<Real>& out) {
  // Eq. 6.11.
  const Real theta = Real(row.theta) + (row.fixed ? Real(0) : q);
  const Real ct = km::cos(theta), st = km::sin(theta);
  const Real ca = km::cos(Real(row.alpha)), sa = km::sin(Real(row.alpha));
  const Real r = Real(row.r);
  out.R[0][0] = ct;
  out.R[0][1] = -st * ca;
  out.R[0][2] = st * sa;
  out.p[0] = r * ct;
  out.R[1][0] = st;
  out.R[1][1] = ct * ca;
  out.R[1][2] = -ct * sa;
  out.p[1] = r * st;
  out.R[2][0] = 0;
  out.R[2][1] = sa;
  out.R[2][2] = ca;
  out.p[2] = Real(row.d);
}

template <typename Real>
void dh_chain(const DhRow* rows, uint8_t count, const Real* q, Pose<Real>& out) {
  Pose<Real> acc, step, next;
  pose_identity(acc);
  uint8_t joint = 0;
  for (uint8_t i = 0; i < count; ++i) {
    const Real angle = rows[i].fixed ? Real(0) : q[joint++];
    dh_transform(rows[i], angle, step);
    pose_compose(acc, step, next);
    acc = next;
  }
  out = acc;
}

const DhRow* table61(Side stance) { return stance == Side::kLeft ? kTable61Left : kTable61Right; }

template <typename Real>
void table61_com(Side stance, const Real q_stance[6], Pose<Real>& out) {
  dh_chain(table61(stance), 7, q_stance, out);  // eq. 6.12: T1^0 .. T7^6
}

template <typename Real>
void table61_swing_foot(Side stance, const Real q[12], Pose<Real>& out) {
  dh_chain(table61(stance), kTable61Rows, q, out);  // eq. 6.13: T1^0 .. T14^13
}

void leg_dh_rows(Side side, const LegGeometry& g, DhRow out[kLegDhRows]) {
  const double s = side == Side::kLeft ? 1.0 : -1.0;
  // Dummy: pelvis -> the hip point, z along the hip yaw axis.
  out[0] = {s * g.hip_half_width, 90 * kD, 0, 0, true};
  out[1] = {0, 0, 0, 90 * kD, false};                 // hip yaw (+z), next z = +x
  out[2] = {0, -90 * kD, 0, -90 * kD, false};         // hip roll (+x), next z = +y, x down the leg
  out[3] = {g.thigh, 0, 0, 0, false};                 // hip pitch (+y)
  out[4] = {g.knee_link, 0, 0, 0, false};             // upper knee (+y)
  out[5] = {g.shank, 0, 0, 0, false};                 // lower knee (+y)
  out[6] = {0, 0, 0, 90 * kD, false};                 // ankle pitch (+y), next z = +x
  out[7] = {g.ankle_height, 0, 0, -90 * kD, false};   // ankle roll (+x), down to the sole
  out[8] = {0, -90 * kD, 0, 90 * kD, true};           // dummy: sole axes = pelvis axes at zero
}

template <typename Real>
void leg_fk_servos(Side side, const Real q[kLegServos], Pose<Real>& out, const LegGeometry& g) {
  DhRow rows[kLegDhRows];
  leg_dh_rows(side, g, rows);
  dh_chain(rows, kLegDhRows, q, out);
}

template <typename Real>
void leg_servo_angles(const Real q[kLegJoints], Real servos[kLegServos]) {
  servos[0] = q[kHipYaw];
  servos[1] = q[kHipRoll];
  servos[2] = q[kHipPitch];
  servos[3] = q[kKnee] / 2;
  servos[4] = q[kKnee] / 2;
  servos[5] = q[kAnklePitch];
  servos[6] = q[kAnkleRoll];
}

template <typename Real>
void leg_fk(Side side, const Real q[kLegJoints], Pose<Real>& out, const LegGeometry& g) {
  Real servos[kLegServos];
  leg_servo_angles(q, servos);
  leg_fk_servos(side, servos, out, g);
}

#define WALK_DH_INSTANTIATE(Real)                                                                   \
  template void pose_identity<Real>(Pose<Real>&);                                                   \
  template void pose_compose<Real>(const Pose<Real>&, const Pose<Real>&, Pose<Real>&);              \
  template void dh_transform<Real>(const DhRow&, Real, Pose<Real>&);                                \
  template void dh_chain<Real>(const DhRow*, uint8_t, const Real*, Pose<Real>&);                    \
  template void table61_com<Real>(Side, const Real*, Pose<Real>&);                                  \
  template void table61_swing_foot<Real>(Side, const Real*, Pose<Real>&);                           \
  template void leg_fk_servos<Real>(Side, const Real*, Pose<Real>&, const LegGeometry&);            \
  template void leg_servo_angles<Real>(const Real*, Real*);                                         \
  template void leg_fk<Real>(Side, const Real*, Pose<Real>&, const LegGeometry&);
WALK_DH_INSTANTIATE(float)
WALK_DH_INSTANTIATE(double)
WALK_DH_INSTANTIATE(Fixed)  // fixed.hpp: the ATmega128 without float

}  // namespace walk
