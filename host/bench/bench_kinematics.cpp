// bench_kinematics: the leg kinematics' figures for `make bench` (cm5_os/walk,
// thesis chapter 6), on one host core, double precision, -O3:
//
//   kin.pieper_leg_ns                 Pieper's closed-form IK of one leg (6.4),
//                                     mean over random reachable poses
//   kin.fk_leg_ns                     the D-H forward kinematics of one leg
//   kin.<method>_iterations, _us      the numeric methods (6.3) from the
//                                     walking crouch to the same poses, to
//                                     1e-5 m and 1e-4 rad: mean iterations and
//                                     mean time per solve; pseudo_inverse is the
//                                     damped one, pseudo_inverse_undamped eq. 6.19
//                                     as printed, gradient_descent 6.3.1,
//                                     stochastic algorithm 1 (6.3.2)
//
// Prints `RESULT <name> <value> <unit> <limit|null>` lines; other lines are notes.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "cm5_os/walk/dh.hpp"
#include "cm5_os/walk/numeric_ik.hpp"
#include "cm5_os/walk/pieper.hpp"
#include "tests/support/leg_samples.hpp"

namespace {

using leg_samples::random_step;
using Clock = std::chrono::steady_clock;
using walk::Pose;
using walk::Side;

void result(const char* name, double value, const char* unit, double limit = NAN) {
  if (std::isnan(limit)) std::printf("RESULT %s %.6g %s null\n", name, value, unit);
  else std::printf("RESULT %s %.6g %s %.6g\n", name, value, unit, limit);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main() {
  std::mt19937 rng(2010);
  const int kPoses = 4096;
  std::vector<Pose<double>> targets(kPoses);
  std::vector<walk::Side> sides(kPoses);
  for (int n = 0; n < kPoses; ++n) {
    double q[6];
    random_step(rng, q);
    sides[n] = n % 2 ? Side::kLeft : Side::kRight;
    walk::leg_fk(sides[n], q, targets[n]);
  }

  // Pieper: many passes over the poses; the sum of the angles keeps the
  // compiler from dropping the work.
  const int kPasses = 200;
  double checksum = 0;
  int failures = 0;
  Clock::time_point start = Clock::now();
  for (int pass = 0; pass < kPasses; ++pass)
    for (int n = 0; n < kPoses; ++n) {
      double q[6];
      failures += walk::pieper_leg(sides[n], targets[n], q) != walk::IkStatus::kOk;
      checksum += q[walk::kKnee];
    }
  const double pieper_ns = seconds_since(start) * 1e9 / (double(kPasses) * kPoses);

  start = Clock::now();
  double q_fk[6];
  walk::walking_crouch(q_fk);
  for (int pass = 0; pass < kPasses; ++pass)
    for (int n = 0; n < kPoses; ++n) {
      Pose<double> foot;
      q_fk[0] = n * 1e-4;
      walk::leg_fk(sides[n], q_fk, foot);
      checksum += foot.p[2];
    }
  const double fk_ns = seconds_since(start) * 1e9 / (double(kPasses) * kPoses);
  std::printf("pieper: %d poses x %d passes, %d failures (checksum %.3f)\n", kPoses, kPasses, failures, checksum);
  result("kin.pieper_leg_ns", pieper_ns, "ns", 1000);
  result("kin.fk_leg_ns", fk_ns, "ns");

  struct Method {
    walk::NumericMethod method;
    const char* name;
    uint16_t cap;
  } methods[] = {{walk::NumericMethod::kDampedPseudoInverse, "pseudo_inverse", 100},
                 {walk::NumericMethod::kJacobianTranspose, "jacobian_transpose", 20000},
                 {walk::NumericMethod::kPseudoInverse, "pseudo_inverse_undamped", 100},
                 {walk::NumericMethod::kGradientDescent, "gradient_descent", 20000},
                 {walk::NumericMethod::kStochastic, "stochastic", 60000}};
  const int kSolves = 1024;
  for (const Method& m : methods) {
    walk::NumericIkOptions<double> options;
    options.max_iterations = m.cap;
    long iterations = 0;
    int converged = 0;
    start = Clock::now();
    for (int n = 0; n < kSolves; ++n) {
      double q[6];
      walk::walking_crouch(q);
      walk::NumericIkResult<double> r = walk::numeric_ik(m.method, sides[n], targets[n], q, options);
      iterations += r.iterations;
      converged += r.status == walk::IkStatus::kOk;
    }
    const double us = seconds_since(start) * 1e6 / kSolves;
    std::printf("%s: %d/%d converged to 1e-5 m and 1e-4 rad (cap %u)\n", m.name, converged, kSolves, m.cap);
    char name[64];
    std::snprintf(name, sizeof name, "kin.%s_iterations", m.name);
    result(name, double(iterations) / kSolves, "iterations");
    std::snprintf(name, sizeof name, "kin.%s_us", m.name);
    result(name, us, "us");
  }
  return failures == 0 ? 0 : 1;
}
