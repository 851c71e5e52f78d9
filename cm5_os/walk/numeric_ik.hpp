// Numeric inverse kinematics of one leg from its forward kinematics (thesis
// 6.3): the Jacobian of eq. 6.17 built column by column with eq. 6.20 and
// the +pi/2 derivative of eq. 6.21, then iterated to the target pose with
//  - the Jacobian transpose (6.3.4, eq. 6.22), its step alpha chosen each
//    iteration as the one that minimises the linearised error
//    (alpha = <e, J J^T e> / |J J^T e|^2);
//  - the pseudo-inverse (6.3.3, eq. 6.19) as damped least squares,
//    dtheta = J^T (J J^T + lambda^2 I)^-1 e, which is the pseudo-inverse far
//    from singularities and stays bounded at the straight leg, where J loses
//    its vertical row (6.3.3 notes the plain method goes unstable there).
// The error vector weights the orientation as 6.3.1 does: positions in mm
// (the thesis's unit, table 6.1), the orientation error (the rotation vector
// between the frames, unit-free) times 50.
// Every step is also capped at max_step rad per joint. The plain
// pseudo-inverse (eq. 6.19 as printed, lambda = 0) is there to show what the
// damping buys near the straight leg. Gradient descent (6.3.1) and the
// stochastic algorithm 1 (6.3.2) search on the scalar evaluation instead:
// search_ik.hpp, reached through the same numeric_ik().
#pragma once
#include "pieper.hpp"

namespace walk {

enum class NumericMethod : uint8_t {
  kJacobianTranspose,    // 6.3.4, eq. 6.22
  kDampedPseudoInverse,  // 6.3.3, eq. 6.19 with damping (options.damping)
  kPseudoInverse,        // 6.3.3, eq. 6.19 as printed: no damping
  kGradientDescent,      // 6.3.1 (search_ik.hpp)
  kStochastic,           // 6.3.2, algorithm 1 (search_ik.hpp)
};

template <typename Real>
struct NumericIkOptions {
  Real tolerance_m = Real(1e-5);
  Real tolerance_rad = Real(1e-4);
  uint16_t max_iterations = 2000;
  Real orientation_weight = 50;  // 6.3.1: per unit of orientation, against mm
  Real damping = Real(2);        // lambda, in the weighted units (mm)
  Real max_step = Real(0.2);     // rad per joint per iteration
  // Gradient descent: the first step's length (rad), then adapted.
  Real gradient_step = Real(0.01);
  // Algorithm 1: the random step's size per unit of evaluation (rad per
  // weighted mm), the accumulator's damping factor, and the generator's seed.
  Real stochastic_scale = Real(0.0005);
  Real stochastic_damping = Real(0.9);
  uint32_t seed = 2010;
};

template <typename Real>
struct NumericIkResult {
  IkStatus status;
  uint16_t iterations;
  Real position_error_m;
  Real orientation_error_rad;
  Real largest_step_rad;  // over all iterations
};

// The 6x6 Jacobian of the sole pose over the six joints (rows: position in
// m, then the angular velocity), by eq. 6.20-6.21. The knee's column is the
// mean of the two knee servos' (each moves by half the knee).
template <typename Real>
void leg_jacobian(Side side, const Real q[kLegJoints], Real jacobian[6][kLegJoints],
                  const LegGeometry& g = kFumanoid2009Leg);

// The pose error: position (target - current) in m and the rotation vector
// taking current to target, in the pelvis frame.
template <typename Real>
void pose_error(const Pose<Real>& current, const Pose<Real>& target, Real error[6]);

// Whether the ankle is within the leg's reach for this sole pose.
template <typename Real>
bool leg_reaches(Side side, const Pose<Real>& target, const LegGeometry& g = kFumanoid2009Leg);

// The common stopping rule: stores the position and orientation errors of
// `current` in `result` and says whether both are within the tolerances.
template <typename Real>
bool pose_converged(const Pose<Real>& current, const Pose<Real>& target, const NumericIkOptions<Real>& options,
                    NumericIkResult<Real>& result);

// Iterates from q (the initial guess, updated in place) towards the target.
// kUnreachable at once when the ankle is out of the leg's reach.
template <typename Real>
NumericIkResult<Real> numeric_ik(NumericMethod method, Side side, const Pose<Real>& target, Real q[kLegJoints],
                                 const NumericIkOptions<Real>& options = NumericIkOptions<Real>(),
                                 const LegGeometry& g = kFumanoid2009Leg);

}  // namespace walk
