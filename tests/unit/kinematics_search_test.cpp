// The numeric IK methods of thesis 6.3 side by side: gradient descent with
// the weighted evaluation of 6.3.1, the stochastic algorithm 1 (6.3.2), the
// plain and the damped Jacobian pseudo-inverse (6.3.3) and the transpose
// (6.3.4): FK-IK round trips against Pieper's closed form (6.4), the
// evaluation function itself, and the straight-leg singularity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "cm5_os/walk/dh.hpp"
#include "cm5_os/walk/numeric_ik.hpp"
#include "cm5_os/walk/pieper.hpp"
#include "cm5_os/walk/search_ik.hpp"
#include "support/leg_samples.hpp"

namespace {

using leg_samples::random_step;
using walk::NumericMethod;
using walk::Pose;
using walk::Side;

double distance(const Pose<double>& a, const Pose<double>& b) {
  return std::sqrt((a.p[0] - b.p[0]) * (a.p[0] - b.p[0]) + (a.p[1] - b.p[1]) * (a.p[1] - b.p[1]) +
                   (a.p[2] - b.p[2]) * (a.p[2] - b.p[2]));
}

struct Tally {
  int converged = 0;
  double mean_iterations = 0, worst_position_m = 0, worst_joint_rad = 0;
};

// FK of random joints -> the method from the crouch -> FK again, against
// Pieper's solution of the same target.
Tally round_trips(NumericMethod method, int targets, uint16_t cap, Side side) {
  std::mt19937 rng(61);
  walk::NumericIkOptions<double> options;
  options.max_iterations = cap;
  Tally t;
  for (int n = 0; n < targets; ++n) {
    double truth[6], q[6], closed[6];
    random_step(rng, truth);
    Pose<double> target, reached;
    walk::leg_fk(side, truth, target);
    walk::walking_crouch(q);
    walk::NumericIkResult<double> r = walk::numeric_ik(method, side, target, q, options);
    walk::leg_fk(side, q, reached);
    t.converged += r.status == walk::IkStatus::kOk;
    t.mean_iterations += r.iterations / double(targets);
    t.worst_position_m = std::max(t.worst_position_m, distance(reached, target));
    EXPECT_EQ(walk::pieper_leg(side, target, closed), walk::IkStatus::kOk);
    for (int j = 0; j < 6; ++j) t.worst_joint_rad = std::max(t.worst_joint_rad, std::fabs(q[j] - closed[j]));
  }
  return t;
}

TEST(KinematicsSearch, GradientDescentRoundTripsToTheSameAccuracy) {
  const int kTargets = 60;
  Tally t = round_trips(NumericMethod::kGradientDescent, kTargets, 20000, Side::kLeft);
  std::printf("gradient descent: %d/%d, mean %.0f iterations, worst %.3g m, joints within %.3g rad of Pieper\n",
              t.converged, kTargets, t.mean_iterations, t.worst_position_m, t.worst_joint_rad);
  EXPECT_EQ(t.converged, kTargets);
  EXPECT_LT(t.worst_position_m, 1e-5 + 1e-12);
  EXPECT_LT(t.worst_joint_rad, 1e-2);
}

TEST(KinematicsSearch, StochasticAlgorithm1RoundTripsToTheSameAccuracy) {
  const int kTargets = 60;
  Tally t = round_trips(NumericMethod::kStochastic, kTargets, 40000, Side::kRight);
  std::printf("stochastic (algorithm 1): %d/%d, mean %.0f iterations, worst %.3g m, joints within %.3g rad of Pieper\n",
              t.converged, kTargets, t.mean_iterations, t.worst_position_m, t.worst_joint_rad);
  EXPECT_EQ(t.converged, kTargets);
  EXPECT_LT(t.worst_position_m, 1e-5 + 1e-12);
  EXPECT_LT(t.worst_joint_rad, 1e-2);
}

TEST(KinematicsSearch, PlainPseudoInverseRoundTripsAwayFromTheSingularity) {
  const int kTargets = 100;
  Tally t = round_trips(NumericMethod::kPseudoInverse, kTargets, 50, Side::kLeft);
  std::printf("pseudo-inverse (eq. 6.19, no damping): %d/%d, mean %.1f iterations\n", t.converged, kTargets,
              t.mean_iterations);
  EXPECT_EQ(t.converged, kTargets);
  EXPECT_LT(t.worst_joint_rad, 1e-2);
  EXPECT_LT(t.mean_iterations, 10);
}

// The thesis's ordering of 6.3: the Jacobian methods need far fewer
// iterations than the searches on the scalar evaluation, and algorithm 1
// needs fewer FK calls than gradient descent (one per iteration against
// one per joint plus the line search's).
TEST(KinematicsSearch, MethodsRankAsTheThesisSays) {
  const int kTargets = 30;
  double pinv = round_trips(NumericMethod::kDampedPseudoInverse, kTargets, 100, Side::kLeft).mean_iterations;
  double gradient = round_trips(NumericMethod::kGradientDescent, kTargets, 20000, Side::kLeft).mean_iterations;
  double stochastic = round_trips(NumericMethod::kStochastic, kTargets, 40000, Side::kLeft).mean_iterations;
  EXPECT_LT(pinv * 20, gradient);
  EXPECT_LT(stochastic, gradient * (walk::kLegJoints + 1));  // FK calls: one a trial against at least 7
}

// Over the whole workspace (the servo ranges of robot_model.cpp, knee 0.05
// to 2 rad), warm-started as a walking engine would be (the last cycle's
// joints, here the truth 0.1 rad off on every joint): every method returns
// to the pose. The Jacobian methods converge on every target; the two
// searches, slow where the leg is nearly stretched (the evaluation's
// valley along the knee is flat there), end within 0.1 mm of the ones they
// miss within the cap. The joints are not compared with the truth here:
// a target with the knee 0.077 rad from straight, warm-started 0.1 rad off
// (past straight), brings the pseudo-inverses to the mirrored solution with
// the knee bent backwards (-0.079 rad), the same pose; the solvers know no
// joint limits yet (docs/kinematics.md). The crouch tests above compare
// joints.
TEST(KinematicsSearch, WarmStartedRoundTripsOverTheWholeWorkspace) {
  std::uniform_real_distribution<double> u(0, 1);
  const int kTargets = 25;
  walk::NumericIkOptions<double> options;
  options.max_iterations = 40000;
  for (NumericMethod method : {NumericMethod::kJacobianTranspose, NumericMethod::kDampedPseudoInverse,
                               NumericMethod::kPseudoInverse, NumericMethod::kGradientDescent,
                               NumericMethod::kStochastic}) {
    std::mt19937 rng(404);
    auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
    int converged = 0;
    double worst_missed = 0;
    for (int n = 0; n < kTargets; ++n) {
      double truth[6] = {in(-0.8, 0.8), in(-0.4, 0.4), in(-1.2, 0.5), in(0.05, 2.0), in(-0.8, 0.8), in(-0.4, 0.4)};
      double q[6];
      for (int j = 0; j < 6; ++j) q[j] = truth[j] + (u(rng) < 0.5 ? -0.1 : 0.1);
      Pose<double> target, reached;
      walk::leg_fk(Side::kRight, truth, target);
      walk::NumericIkResult<double> r = walk::numeric_ik(method, Side::kRight, target, q, options);
      walk::leg_fk(Side::kRight, q, reached);
      if (r.status == walk::IkStatus::kOk) {
        ++converged;
        EXPECT_LT(distance(reached, target), 1e-5 + 1e-12);
      } else {
        worst_missed = std::max(worst_missed, distance(reached, target));
      }
    }
    std::printf("method %d over the workspace: %d/%d converged, the rest within %.3g m\n", static_cast<int>(method),
                converged, kTargets, worst_missed);
    const bool search = method == NumericMethod::kGradientDescent || method == NumericMethod::kStochastic;
    EXPECT_GE(converged, search ? kTargets - 2 : kTargets) << static_cast<int>(method);
    EXPECT_LT(worst_missed, 1e-4) << static_cast<int>(method);
  }
}

TEST(KinematicsSearch, EvaluationWeighsMillimetresAndFiftyTimesTheAxes) {
  double q[6];
  walk::walking_crouch(q);
  Pose<double> goal, moved;
  walk::leg_fk(Side::kLeft, q, goal);
  EXPECT_EQ(walk::pose_evaluation(goal, goal, 50.0), 0.0);
  moved = goal;
  moved.p[0] += 0.003;
  moved.p[2] -= 0.004;
  EXPECT_NEAR(walk::pose_evaluation(moved, goal, 50.0), 5.0, 1e-9);  // 5 mm
  // A small rotation theta about z moves the x and y axes by theta each:
  // sqrt(2) theta, times the weight.
  const double theta = 1e-3;
  moved = goal;
  for (int i = 0; i < 3; ++i) {
    const double x = goal.R[0][i], y = goal.R[1][i];
    moved.R[0][i] = std::cos(theta) * x - std::sin(theta) * y;
    moved.R[1][i] = std::sin(theta) * x + std::cos(theta) * y;
  }
  EXPECT_NEAR(walk::pose_evaluation(moved, goal, 50.0), 50 * std::sqrt(2.0) * theta, 1e-8);
}

TEST(KinematicsSearch, StochasticIsRepeatableBySeed) {
  double truth[6], a[6], b[6], c[6];
  std::mt19937 rng(5);
  random_step(rng, truth);
  Pose<double> target;
  walk::leg_fk(Side::kLeft, truth, target);
  walk::NumericIkOptions<double> options;
  options.max_iterations = 40000;
  walk::walking_crouch(a);
  walk::walking_crouch(b);
  walk::walking_crouch(c);
  walk::NumericIkResult<double> ra = walk::numeric_ik(NumericMethod::kStochastic, Side::kLeft, target, a, options);
  walk::NumericIkResult<double> rb = walk::numeric_ik(NumericMethod::kStochastic, Side::kLeft, target, b, options);
  options.seed = 77;
  walk::NumericIkResult<double> rc = walk::numeric_ik(NumericMethod::kStochastic, Side::kLeft, target, c, options);
  EXPECT_EQ(ra.iterations, rb.iterations);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(a[j], b[j]);
  EXPECT_NE(ra.iterations, rc.iterations);
  EXPECT_EQ(rc.status, walk::IkStatus::kOk);
}

// At the straight leg J loses its vertical row: J J^T is singular and the
// plain pseudo-inverse of eq. 6.19 cannot take a step (6.3.3's warning),
// while the damped one, the transpose and the two searches move off it.
// Towards a leg 0.1 mm short of stretched every method stays finite and
// within its step cap.
TEST(KinematicsSearch, StraightLegSingularityForEveryMethod) {
  walk::NumericIkOptions<double> options;
  options.max_iterations = 30000;
  const double straight[6] = {};
  for (NumericMethod method : {NumericMethod::kJacobianTranspose, NumericMethod::kDampedPseudoInverse,
                               NumericMethod::kPseudoInverse, NumericMethod::kGradientDescent,
                               NumericMethod::kStochastic}) {
    Pose<double> target;
    walk::leg_fk(Side::kRight, straight, target);
    target.p[0] += 0.005;
    target.p[2] += 0.005;
    double q[6] = {};
    walk::NumericIkResult<double> r = walk::numeric_ik(method, Side::kRight, target, q, options);
    for (double v : q) EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(r.largest_step_rad, options.max_step + 1e-12);
    if (method == NumericMethod::kPseudoInverse) {
      EXPECT_EQ(r.status, walk::IkStatus::kNotConverged);
      EXPECT_LE(r.iterations, 1);
      EXPECT_EQ(q[walk::kKnee], 0.0);  // no step was taken
    } else {
      EXPECT_EQ(r.status, walk::IkStatus::kOk) << static_cast<int>(method);
    }

    walk::leg_fk(Side::kRight, straight, target);
    target.p[2] += 1e-4;
    walk::walking_crouch(q);
    r = walk::numeric_ik(method, Side::kRight, target, q, options);
    for (double v : q) EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(r.largest_step_rad, options.max_step + 1e-12);
    EXPECT_LT(r.position_error_m, 1e-3);
    std::printf("method %d: towards the stretched leg status %d after %d iterations, %.3g m off\n",
                static_cast<int>(method), static_cast<int>(r.status), r.iterations, r.position_error_m);
  }
}

}  // namespace
