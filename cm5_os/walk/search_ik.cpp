#include "search_ik.hpp"

#include "kin_math.hpp"

namespace walk {

namespace {

constexpr double kMmPerM = 1000.0;

// xorshift32 (Marsaglia 2003): a deterministic generator in four bytes of
// state, no library; the same seed gives the same solve on every target.
struct Xorshift32 {
  uint32_t state;
  uint32_t next() {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
  }
  // Uniform in [-1, 1).
  template <typename Real>
  Real symmetric() {
    return Real(static_cast<int32_t>(next() >> 8) - (1L << 23)) / Real(1L << 23);
  }
};

template <typename Real>
Real evaluate(Side side, const Real q[kLegJoints], const Pose<Real>& target, const NumericIkOptions<Real>& options,
              const LegGeometry& g, Pose<Real>& pose) {
  leg_fk(side, q, pose, g);
  return pose_evaluation(pose, target, options.orientation_weight);
}

}  // namespace

template <typename Real>
Real pose_evaluation(const Pose<Real>& current, const Pose<Real>& target, Real orientation_weight) {
  Real position = 0, orientation = 0;
  for (uint8_t i = 0; i < 3; ++i) {
    const Real dp = (target.p[i] - current.p[i]) * Real(kMmPerM);
    position += dp * dp;
    for (uint8_t c = 0; c < 3; ++c) {
      const Real da = target.R[i][c] - current.R[i][c];
      orientation += da * da;
    }
  }
  return km::sqrt(position + orientation_weight * orientation_weight * orientation);
}

template <typename Real>
NumericIkResult<Real> gradient_descent_ik(Side side, const Pose<Real>& target, Real q[kLegJoints],
                                          const NumericIkOptions<Real>& options, const LegGeometry& g) {
  NumericIkResult<Real> result{IkStatus::kNotConverged, 0, 0, 0, 0};
  // Forward differences: h near the square root of the precision.
  const Real h = Real(sizeof(Real) == sizeof(float) ? 3e-4 : 1e-7);
  Real step = options.gradient_step;
  Pose<Real> pose;
  Real value = evaluate(side, q, target, options, g, pose);
  for (;;) {
    if (pose_converged(pose, target, options, result)) {
      result.status = IkStatus::kOk;
      return result;
    }
    if (result.iterations >= options.max_iterations) return result;
    ++result.iterations;
    // Fig. 6.6: the gradient, one FK per joint.
    Real gradient[kLegJoints], norm2 = 0;
    for (uint8_t j = 0; j < kLegJoints; ++j) {
      Real probe[kLegJoints];
      for (uint8_t k = 0; k < kLegJoints; ++k) probe[k] = q[k];
      probe[j] += h;
      Pose<Real> unused;
      gradient[j] = (evaluate(side, probe, target, options, g, unused) - value) / h;
      norm2 += gradient[j] * gradient[j];
    }
    const Real norm = km::sqrt(norm2);
    if (!(norm > 0)) return result;
    // Down the gradient by `step` rad; halve until the evaluation improves.
    bool improved = false;
    for (uint8_t tries = 0; tries < 40 && !improved; ++tries) {
      Real trial[kLegJoints];
      for (uint8_t j = 0; j < kLegJoints; ++j) trial[j] = q[j] - step * gradient[j] / norm;
      Pose<Real> trial_pose;
      const Real trial_value = evaluate(side, trial, target, options, g, trial_pose);
      if (trial_value < value) {
        for (uint8_t j = 0; j < kLegJoints; ++j) q[j] = trial[j];
        value = trial_value;
        pose = trial_pose;
        if (step > result.largest_step_rad) result.largest_step_rad = step;
        improved = true;
        step = step * 2 > options.max_step ? options.max_step : step * 2;
      } else {
        step /= 2;
      }
    }
    if (!improved) return result;  // stalled: no step along the gradient helps
  }
}

template <typename Real>
NumericIkResult<Real> stochastic_ik(Side side, const Pose<Real>& target, Real q[kLegJoints],
                                    const NumericIkOptions<Real>& options, const LegGeometry& g) {
  NumericIkResult<Real> result{IkStatus::kNotConverged, 0, 0, 0, 0};
  Xorshift32 rng{options.seed ? options.seed : 1u};
  // The shape of the random step: the hip yaw and the rolls move the sole
  // less per radian than the pitches do, so they get larger steps.
  const Real shape[kLegJoints] = {Real(1.5), Real(1.5), Real(1), Real(1), Real(1), Real(1.5)};
  Real accumulator[kLegJoints] = {0, 0, 0, 0, 0, 0};
  Pose<Real> pose;
  Real last = evaluate(side, q, target, options, g, pose);  // init last evaluation
  for (;;) {                                                // while optimal evaluation not reached
    if (pose_converged(pose, target, options, result)) {
      result.status = IkStatus::kOk;
      return result;
    }
    if (result.iterations >= options.max_iterations) return result;
    ++result.iterations;
    const Real size = options.stochastic_scale * last;
    Real step[kLegJoints], trial[kLegJoints], largest = 0;
    for (uint8_t j = 0; j < kLegJoints; ++j) {  // step = small random vector
      step[j] = size * shape[j] * rng.symmetric<Real>();
      Real move = accumulator[j] + step[j];
      move = km::clamp(move, -options.max_step, options.max_step);
      trial[j] = q[j] + move;
      if (km::fabs(move) > largest) largest = km::fabs(move);
    }
    Pose<Real> trial_pose;
    const Real value = evaluate(side, trial, target, options, g, trial_pose);
    if (value < last) {
      // Algorithm 1's two lines read so that the joints land where the
      // evaluation was made: joints += accumulator + step, then
      // accumulator += step.
      for (uint8_t j = 0; j < kLegJoints; ++j) {
        q[j] = trial[j];
        accumulator[j] = km::clamp(accumulator[j] + step[j], -options.max_step, options.max_step);
      }
      last = value;  // update last evaluation
      pose = trial_pose;
      if (largest > result.largest_step_rad) result.largest_step_rad = largest;
    } else {
      for (uint8_t j = 0; j < kLegJoints; ++j) accumulator[j] *= options.stochastic_damping;
    }
  }
}

#define WALK_SEARCH_INSTANTIATE(Real)                                                                       \
  template Real pose_evaluation<Real>(const Pose<Real>&, const Pose<Real>&, Real);                          \
  template NumericIkResult<Real> gradient_descent_ik<Real>(Side, const Pose<Real>&, Real*,                  \
                                                           const NumericIkOptions<Real>&, const LegGeometry&); \
  template NumericIkResult<Real> stochastic_ik<Real>(Side, const Pose<Real>&, Real*, const NumericIkOptions<Real>&, \
                                                     const LegGeometry&);
WALK_SEARCH_INSTANTIATE(float)
WALK_SEARCH_INSTANTIATE(double)

}  // namespace walk
