#include "numeric_ik.hpp"

#include "kin_math.hpp"
#include "search_ik.hpp"

namespace walk {

namespace {

constexpr uint8_t kDim = 6;
constexpr double kMmPerM = 1000.0;

// Solves A x = b for a symmetric positive definite 6x6 A (Cholesky, in place).
template <typename Real>
bool solve_spd(Real a[kDim][kDim], Real b[kDim]) {
  for (uint8_t j = 0; j < kDim; ++j) {
    Real sum = a[j][j];
    for (uint8_t k = 0; k < j; ++k) sum -= a[j][k] * a[j][k];
    if (!(sum > 0)) return false;
    a[j][j] = km::sqrt(sum);
    for (uint8_t i = j + 1; i < kDim; ++i) {
      Real v = a[i][j];
      for (uint8_t k = 0; k < j; ++k) v -= a[i][k] * a[j][k];
      a[i][j] = v / a[j][j];
    }
  }
  for (uint8_t i = 0; i < kDim; ++i) {
    for (uint8_t k = 0; k < i; ++k) b[i] -= a[i][k] * b[k];
    b[i] /= a[i][i];
  }
  for (int8_t i = kDim - 1; i >= 0; --i) {
    for (uint8_t k = i + 1; k < kDim; ++k) b[i] -= a[k][i] * b[k];
    b[i] /= a[i][i];
  }
  return true;
}

}  // namespace

// The hip-ankle distance a target asks for, to report unreachable targets.
template <typename Real>
bool leg_reaches(Side side, const Pose<Real>& target, const LegGeometry& g) {
  const Real s = side == Side::kLeft ? Real(1) : Real(-1);
  Real d2 = 0;
  for (uint8_t i = 0; i < 3; ++i) {
    Real hip = i == 1 ? s * Real(g.hip_half_width) : Real(0);
    Real v = target.p[i] + target.R[i][2] * Real(g.ankle_height) - hip;
    d2 += v * v;
  }
  Real knee;
  return knee_from_distance(km::sqrt(d2), g, knee);
}

template <typename Real>
bool pose_converged(const Pose<Real>& current, const Pose<Real>& target, const NumericIkOptions<Real>& options,
                    NumericIkResult<Real>& result) {
  Real e[6];
  pose_error(current, target, e);
  result.position_error_m = km::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  result.orientation_error_rad = km::sqrt(e[3] * e[3] + e[4] * e[4] + e[5] * e[5]);
  return result.position_error_m <= options.tolerance_m && result.orientation_error_rad <= options.tolerance_rad;
}

template <typename Real>
void leg_jacobian(Side side, const Real q[kLegJoints], Real jacobian[6][kLegJoints], const LegGeometry& g) {
  DhRow rows[kLegDhRows];
  leg_dh_rows(side, g, rows);
  Real servos[kLegServos];
  leg_servo_angles(q, servos);
  // The row transforms, their prefix products and the whole chain.
  Pose<Real> t[kLegDhRows], prefix[kLegDhRows + 1];
  pose_identity(prefix[0]);
  uint8_t joint = 0;
  for (uint8_t i = 0; i < kLegDhRows; ++i) {
    dh_transform(rows[i], rows[i].fixed ? Real(0) : servos[joint++], t[i]);
    pose_compose(prefix[i], t[i], prefix[i + 1]);
  }
  const Pose<Real>& whole = prefix[kLegDhRows];
  Real servo_columns[6][kLegServos];
  Pose<Real> suffix, tmp;
  pose_identity(suffix);  // the product of the rows after row i
  joint = kLegServos;
  for (int8_t i = kLegDhRows - 1; i >= 0; --i) {
    if (!rows[i].fixed) {
      --joint;
      // Eq. 6.21: d Rot_z(theta)/d theta is Rot_z(theta + pi/2) with the
      // z row and the homogeneous 1 gone, so eq. 6.11 at theta + pi/2 with
      // its third row zeroed is dT/dtheta.
      Pose<Real> dt;
      dh_transform(rows[i], servos[joint] + Real(km::kPi / 2), dt);
      dt.R[2][0] = dt.R[2][1] = dt.R[2][2] = dt.p[2] = 0;
      // Eq. 6.20: prefix * dT * suffix; dT's bottom row is 0, so the
      // prefix's translation drops out.
      Pose<Real> left;
      for (uint8_t r = 0; r < 3; ++r) {
        for (uint8_t c = 0; c < 3; ++c)
          left.R[r][c] = prefix[i].R[r][0] * dt.R[0][c] + prefix[i].R[r][1] * dt.R[1][c] + prefix[i].R[r][2] * dt.R[2][c];
        left.p[r] = prefix[i].R[r][0] * dt.p[0] + prefix[i].R[r][1] * dt.p[1] + prefix[i].R[r][2] * dt.p[2];
      }
      Pose<Real> d;
      pose_compose(left, suffix, d);
      // Position rows: d p; orientation rows: the axial vector of dR R^T.
      Real w[3][3];
      for (uint8_t r = 0; r < 3; ++r)
        for (uint8_t c = 0; c < 3; ++c)
          w[r][c] = d.R[r][0] * whole.R[c][0] + d.R[r][1] * whole.R[c][1] + d.R[r][2] * whole.R[c][2];
      servo_columns[0][joint] = d.p[0];
      servo_columns[1][joint] = d.p[1];
      servo_columns[2][joint] = d.p[2];
      servo_columns[3][joint] = w[2][1];
      servo_columns[4][joint] = w[0][2];
      servo_columns[5][joint] = w[1][0];
    }
    pose_compose(t[i], suffix, tmp);
    suffix = tmp;
  }
  for (uint8_t r = 0; r < 6; ++r) {
    jacobian[r][kHipYaw] = servo_columns[r][0];
    jacobian[r][kHipRoll] = servo_columns[r][1];
    jacobian[r][kHipPitch] = servo_columns[r][2];
    jacobian[r][kKnee] = (servo_columns[r][3] + servo_columns[r][4]) / 2;
    jacobian[r][kAnklePitch] = servo_columns[r][5];
    jacobian[r][kAnkleRoll] = servo_columns[r][6];
  }
}

template <typename Real>
void pose_error(const Pose<Real>& current, const Pose<Real>& target, Real error[6]) {
  for (uint8_t i = 0; i < 3; ++i) error[i] = target.p[i] - current.p[i];
  // Half the sum of the axes' cross products: the rotation vector for small
  // errors, and zero only when the frames agree (or are opposite, which the
  // iteration never approaches from a near guess).
  Real w[3] = {0, 0, 0};
  for (uint8_t c = 0; c < 3; ++c) {
    const Real ax = current.R[0][c], ay = current.R[1][c], az = current.R[2][c];
    const Real bx = target.R[0][c], by = target.R[1][c], bz = target.R[2][c];
    w[0] += ay * bz - az * by;
    w[1] += az * bx - ax * bz;
    w[2] += ax * by - ay * bx;
  }
  for (uint8_t i = 0; i < 3; ++i) error[3 + i] = w[i] / 2;
}

template <typename Real>
NumericIkResult<Real> numeric_ik(NumericMethod method, Side side, const Pose<Real>& target, Real q[kLegJoints],
                                 const NumericIkOptions<Real>& options, const LegGeometry& g) {
  NumericIkResult<Real> result{IkStatus::kNotConverged, 0, 0, 0, 0};
  if (!leg_reaches(side, target, g)) {
    result.status = IkStatus::kUnreachable;
    return result;
  }
  if (method == NumericMethod::kGradientDescent) return gradient_descent_ik(side, target, q, options, g);
  if (method == NumericMethod::kStochastic) return stochastic_ik(side, target, q, options, g);
  const Real damping = method == NumericMethod::kPseudoInverse ? Real(0) : options.damping;
  const Real weight[6] = {Real(kMmPerM), Real(kMmPerM), Real(kMmPerM), options.orientation_weight,
                          options.orientation_weight, options.orientation_weight};
  for (;;) {
    Pose<Real> current;
    leg_fk(side, q, current, g);
    Real e[6];
    pose_error(current, target, e);
    result.position_error_m = km::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    result.orientation_error_rad = km::sqrt(e[3] * e[3] + e[4] * e[4] + e[5] * e[5]);
    if (result.position_error_m <= options.tolerance_m && result.orientation_error_rad <= options.tolerance_rad) {
      result.status = IkStatus::kOk;
      return result;
    }
    if (result.iterations >= options.max_iterations) return result;
    ++result.iterations;

    Real jac[6][kLegJoints];
    leg_jacobian(side, q, jac, g);
    for (uint8_t r = 0; r < 6; ++r) {
      e[r] *= weight[r];
      for (uint8_t c = 0; c < kLegJoints; ++c) jac[r][c] *= weight[r];
    }
    Real step[kLegJoints];
    if (method == NumericMethod::kJacobianTranspose) {
      // Eq. 6.22 with the alpha that minimises |e - alpha J J^T e|.
      Real jte[kLegJoints], jjte[6];
      for (uint8_t c = 0; c < kLegJoints; ++c) {
        jte[c] = 0;
        for (uint8_t r = 0; r < 6; ++r) jte[c] += jac[r][c] * e[r];
      }
      Real num = 0, den = 0;
      for (uint8_t r = 0; r < 6; ++r) {
        jjte[r] = 0;
        for (uint8_t c = 0; c < kLegJoints; ++c) jjte[r] += jac[r][c] * jte[c];
        num += e[r] * jjte[r];
        den += jjte[r] * jjte[r];
      }
      const Real alpha = den > 0 ? num / den : Real(0);
      for (uint8_t c = 0; c < kLegJoints; ++c) step[c] = alpha * jte[c];
    } else {
      // Eq. 6.19 as damped least squares: J^T (J J^T + lambda^2 I)^-1 e.
      Real a[6][6], y[6];
      for (uint8_t r = 0; r < 6; ++r) {
        y[r] = e[r];
        for (uint8_t k = 0; k < 6; ++k) {
          Real v = 0;
          for (uint8_t c = 0; c < kLegJoints; ++c) v += jac[r][c] * jac[k][c];
          a[r][k] = v + (r == k ? damping * damping : Real(0));
        }
      }
      if (!solve_spd(a, y)) return result;
      for (uint8_t c = 0; c < kLegJoints; ++c) {
        step[c] = 0;
        for (uint8_t r = 0; r < 6; ++r) step[c] += jac[r][c] * y[r];
      }
    }
    Real largest = 0;
    for (uint8_t c = 0; c < kLegJoints; ++c) largest = km::fabs(step[c]) > largest ? km::fabs(step[c]) : largest;
    const Real scale = largest > options.max_step ? options.max_step / largest : Real(1);
    if (largest * scale > result.largest_step_rad) result.largest_step_rad = largest * scale;
    for (uint8_t c = 0; c < kLegJoints; ++c) q[c] += step[c] * scale;
  }
}

#define WALK_NUMERIC_INSTANTIATE(Real)                                                                  \
  template void leg_jacobian<Real>(Side, const Real*, Real (*)[kLegJoints], const LegGeometry&);         \
  template void pose_error<Real>(const Pose<Real>&, const Pose<Real>&, Real*);                           \
  template bool leg_reaches<Real>(Side, const Pose<Real>&, const LegGeometry&);                          \
  template bool pose_converged<Real>(const Pose<Real>&, const Pose<Real>&, const NumericIkOptions<Real>&, \
                                     NumericIkResult<Real>&);                                            \
  template NumericIkResult<Real> numeric_ik<Real>(NumericMethod, Side, const Pose<Real>&, Real*,         \
                                                  const NumericIkOptions<Real>&, const LegGeometry&);
WALK_NUMERIC_INSTANTIATE(float)
WALK_NUMERIC_INSTANTIATE(double)

}  // namespace walk
