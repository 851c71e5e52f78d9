// cm5_os/walk in Q3.28 fixed point (fixed.hpp) on the host: its arithmetic
// and functions against <cmath>, and the same FK / Pieper / PIK templates
// instantiated for Fixed against their double build. The AVR image of the
// same code is tests/simavr/walk_kin_simavr_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "cm5_os/walk/dh.hpp"
#include "cm5_os/walk/fixed.hpp"
#include "cm5_os/walk/kin_math.hpp"
#include "cm5_os/walk/pieper.hpp"
#include "cm5_os/walk/pik.hpp"
#include "support/leg_samples.hpp"

namespace {

using leg_samples::random_step;
using walk::Fixed;
using walk::Pose;
using walk::Side;
constexpr double kStep = 1.0 / (1 << 28);

TEST(KinematicsFixed, ArithmeticRoundsToTheNearestStep) {
  EXPECT_EQ(Fixed(1).raw, 1 << 28);
  EXPECT_EQ(Fixed(-0.5).raw, -(1 << 27));
  EXPECT_EQ(Fixed(kStep * 0.6).raw, 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.8, 2.8);
  double worst_mul = 0, worst_div = 0;
  for (int n = 0; n < 20000; ++n) {
    const Fixed a(u(rng)), b(u(rng));
    worst_mul = std::max(worst_mul, std::fabs((a * b).to_double() - a.to_double() * b.to_double()));
    if (std::fabs(b.to_double()) > 0.5)
      worst_div = std::max(worst_div, std::fabs((a / b).to_double() - a.to_double() / b.to_double()));
  }
  EXPECT_LE(worst_mul, 0.5 * kStep + 1e-15);
  EXPECT_LE(worst_div, 1.0 * kStep + 1e-15);
  EXPECT_EQ((4 * Fixed(0.75)).raw, Fixed(3).raw);  // by an integer: exact, out-of-range factor fine
  EXPECT_EQ((Fixed(3) / 2).raw, Fixed(1.5).raw);
}

TEST(KinematicsFixed, FunctionsMatchCmath) {
  double worst_sin = 0, worst_cos = 0, worst_sqrt = 0, worst_acos = 0, worst_atan2 = 0;
  for (double x = -7.9; x < 7.9; x += 0.00071) {
    const Fixed f(x);
    const double v = f.to_double();
    worst_sin = std::max(worst_sin, std::fabs(walk::km::sin(f).to_double() - std::sin(v)));
    worst_cos = std::max(worst_cos, std::fabs(walk::km::cos(f).to_double() - std::cos(v)));
    if (v > 0) worst_sqrt = std::max(worst_sqrt, std::fabs(walk::km::sqrt(f).to_double() - std::sqrt(v)) / std::sqrt(v));
    if (std::fabs(v) <= 1) worst_acos = std::max(worst_acos, std::fabs(walk::km::acos(f).to_double() - std::acos(v)));
  }
  for (double a = -3.14159; a < 3.14159; a += 0.0007)
    for (double r : {1e-5, 1e-3, 0.05, 0.3, 1.0, 2.5}) {
      const Fixed y(r * std::sin(a)), x(r * std::cos(a));
      worst_atan2 =
          std::max(worst_atan2, std::fabs(walk::km::atan2(y, x).to_double() - std::atan2(y.to_double(), x.to_double())));
    }
  std::printf("fixed: sin %.2g cos %.2g sqrt %.2g (relative) acos %.2g atan2 %.2g\n", worst_sin, worst_cos, worst_sqrt,
              worst_acos, worst_atan2);
  EXPECT_LT(worst_sin, 1e-8);
  EXPECT_LT(worst_cos, 1e-8);
  EXPECT_LT(worst_sqrt, 1e-7);
  EXPECT_LT(worst_acos, 1e-7);  // near +-1 the root's error is amplified
  EXPECT_LT(worst_atan2, 4e-8);
  EXPECT_EQ(walk::km::sqrt(Fixed(-1)).raw, 0);
  EXPECT_EQ(walk::km::atan2(Fixed(0), Fixed(0)).raw, 0);
}

// FK in fixed point -> Pieper in fixed point, against the double build of
// the same templates, over the walking workspace, both legs.
TEST(KinematicsFixed, FkAndPieperMatchTheDoubleBuild) {
  std::mt19937 rng(128);
  double worst_p = 0, worst_r = 0, worst_q = 0;
  const int kPoses = 2000;
  for (int n = 0; n < kPoses; ++n) {
    const Side side = n % 2 ? Side::kRight : Side::kLeft;
    double q[6];
    random_step(rng, q);
    Fixed qf[6], back[6];
    for (int j = 0; j < 6; ++j) qf[j] = Fixed(q[j]);
    Pose<double> pd;
    Pose<Fixed> pf;
    walk::leg_fk(side, q, pd);
    walk::leg_fk(side, qf, pf);
    for (int i = 0; i < 3; ++i) {
      worst_p = std::max(worst_p, std::fabs(pf.p[i].to_double() - pd.p[i]));
      for (int k = 0; k < 3; ++k) worst_r = std::max(worst_r, std::fabs(pf.R[i][k].to_double() - pd.R[i][k]));
    }
    ASSERT_EQ(walk::pieper_leg(side, pf, back), walk::IkStatus::kOk) << n;
    for (int j = 0; j < 6; ++j) worst_q = std::max(worst_q, std::fabs(back[j].to_double() - q[j]));
  }
  std::printf("fixed vs double over %d poses: FK %.2g m, %.2g in R; FK -> Pieper joints %.2g rad\n", kPoses, worst_p,
              worst_r, worst_q);
  EXPECT_LT(worst_p, 1e-7);
  EXPECT_LT(worst_r, 1e-7);
  EXPECT_LT(worst_q, 2e-5);  // 250 times finer than a servo's step (5.1e-3 rad)
}

TEST(KinematicsFixed, UnreachableAndPikBehaveAsInDouble) {
  Pose<Fixed> far;
  walk::pose_identity(far);
  far.p[1] = Fixed(0.065);
  far.p[2] = Fixed(-0.40);  // 365 mm below the hip: out of reach
  Fixed q[6] = {Fixed(0.25), 0, 0, 0, 0, 0};
  EXPECT_EQ(walk::pieper_leg(Side::kLeft, far, q), walk::IkStatus::kUnreachable);
  EXPECT_EQ(q[0].raw, Fixed(0.25).raw);
  // PIK and back: sums and halvings, exact.
  walk::LegPik<Fixed> p{Fixed(0.3), Fixed(-0.1), Fixed(0.05), Fixed(0.02), Fixed(-0.03), Fixed(0.2)};
  Fixed joints[6], again[6];
  walk::pik_to_joints(p, joints);
  walk::LegPik<Fixed> back;
  walk::joints_to_pik(joints, back);
  walk::pik_to_joints(back, again);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(joints[j].raw, again[j].raw);
  EXPECT_NEAR(walk::pik_leg_length(Fixed(0.4)).to_double(), walk::pik_leg_length(0.4), 5e-8);
}

}  // namespace
