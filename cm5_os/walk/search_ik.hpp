// The numeric inverses of thesis 6.3 that search on one scalar, the
// evaluation function of 6.3.1, instead of solving the linearised system:
//  - gradient descent (6.3.1, fig. 6.6): the gradient of the evaluation by
//    forward differences, one FK per joint (the cost the thesis names), and
//    a step along it whose length adapts: doubled after a step that
//    improved, halved and retried after one that did not;
//  - the stochastic iterative method (6.3.2, algorithm 1): a random step in
//    joint space, shaped per joint and scaled with the current evaluation,
//    kept when joints + accumulator + step evaluates better, the damped
//    accumulator carrying the successful steps on; one FK per iteration.
// numeric_ik() (numeric_ik.hpp) dispatches to these; they share its
// options, result and stopping rule (1e-5 m and 1e-4 rad by pose_error), so
// the four methods are compared to the same accuracy.
//
// One leg is solved (the pelvis-sole chain of dh.hpp): that is the thesis's
// "separation of the two halves" of the 12-joint chain (6.3.1) built in.
#pragma once
#include "numeric_ik.hpp"

namespace walk {

// Eq. 6.3.1's evaluation: the Euclidean distance between the sole and its
// goal, the position in mm and the frame's three (normalised) axis vectors
// scaled by the orientation weight (50). Zero only at the goal.
template <typename Real>
Real pose_evaluation(const Pose<Real>& current, const Pose<Real>& target, Real orientation_weight);

template <typename Real>
NumericIkResult<Real> gradient_descent_ik(Side side, const Pose<Real>& target, Real q[kLegJoints],
                                          const NumericIkOptions<Real>& options, const LegGeometry& g);
template <typename Real>
NumericIkResult<Real> stochastic_ik(Side side, const Pose<Real>& target, Real q[kLegJoints],
                                    const NumericIkOptions<Real>& options, const LegGeometry& g);

}  // namespace walk
