// The leg kinematics in Q3.28 fixed point and in float on the ATmega128:
// the real image build/avr/walk_kin_test.elf (tests/avr/walk_kin_test) in
// simavr, its answers against the double build of the same templates on the
// host and against the host build of the fixed-point code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>

#include "cm5_os/walk/dh.hpp"
#include "cm5_os/walk/fixed.hpp"
#include "cm5_os/walk/pieper.hpp"
#include "tests/avr/walk_kin_test/host_run.hpp"

namespace {

using walk::Fixed;
using namespace walk_kin_test;

const tests::WalkKinImage& image() {
  static tests::WalkKinImage run = tests::run_walk_kin_image();
  return run;
}

walk::Side side_of(int n) { return n % 2 ? walk::Side::kRight : walk::Side::kLeft; }

TEST(WalkKinSimavr, EveryCaseSolvedInBothFormats) {
  ASSERT_TRUE(image().done) << image().error;
  EXPECT_EQ(image().report.cases_ok, kCases);
}

// Pieper's joints from the AVR, fixed point and float, against the joints
// the cases started from (the double round trip is exact to 1e-12).
TEST(WalkKinSimavr, FixedPointJointsMatchTheDoubleSolution) {
  ASSERT_TRUE(image().done) << image().error;
  double worst_fixed = 0, worst_float = 0;
  for (int n = 0; n < kCases; ++n) {
    double q[kJoints], back[kJoints];
    for (int j = 0; j < kJoints; ++j) q[j] = kCaseJoints[n][j] / 1024.0;
    walk::Pose<double> sole;
    walk::leg_fk(side_of(n), q, sole);
    ASSERT_EQ(walk::pieper_leg(side_of(n), sole, back), walk::IkStatus::kOk);
    for (int j = 0; j < kJoints; ++j) {
      ASSERT_NEAR(back[j], q[j], 1e-12);
      worst_fixed = std::max(worst_fixed, std::fabs(Fixed::from_raw(image().report.fixed_joints[n][j]).to_double() - q[j]));
      worst_float = std::max(worst_float, std::fabs(double(image().report.float_joints[n][j]) - q[j]));
    }
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(Fixed::from_raw(image().report.fixed_sole[n][i]).to_double(), sole.p[i], 1e-7) << "case " << n;
  }
  std::printf("AVR Pieper joints: fixed within %.3g rad of the double solution, float within %.3g rad\n",
              worst_fixed, worst_float);
  EXPECT_LT(worst_fixed, 2e-5);  // the servos resolve 5e-3 rad
  EXPECT_LT(worst_float, 5e-3);
}

// The same fixed-point code on the host gives the AVR's answer to within the
// rounding of the geometry's constants (float on the AVR, double here).
TEST(WalkKinSimavr, HostBuildOfTheFixedPointCodeAgreesWithTheAvr) {
  ASSERT_TRUE(image().done) << image().error;
  int32_t worst = 0;
  for (int n = 0; n < kCases; ++n) {
    Fixed q[kJoints], back[kJoints];
    for (int j = 0; j < kJoints; ++j) q[j] = Fixed::from_raw(static_cast<int32_t>(kCaseJoints[n][j]) * (1 << 18));
    walk::Pose<Fixed> sole;
    walk::leg_fk(side_of(n), q, sole);
    ASSERT_EQ(walk::pieper_leg(side_of(n), sole, back), walk::IkStatus::kOk);
    for (int j = 0; j < kJoints; ++j) worst = std::max(worst, std::abs(back[j].raw - image().report.fixed_joints[n][j]));
  }
  std::printf("host fixed vs AVR fixed: %d counts of 2^-28 at worst\n", worst);
  EXPECT_LE(worst, 4096);  // 1.5e-5 rad
}

// The cycles of one leg on the ATmega128, both formats (docs/kinematics.md
// explains why the fixed-point IK is the slower one with avr-gcc 5.4).
TEST(WalkKinSimavr, CyclesOfOneLegInBothFormats) {
  ASSERT_TRUE(image().done) << image().error;
  tests::WalkKinCycles c = tests::mean_cycles(image().report);
  std::printf("ATmega128 cycles a leg: FK fixed %.0f float %.0f, Pieper fixed %.0f float %.0f, PIK fixed %.0f float %.0f\n",
              c.figure[kFkFixed], c.figure[kFkFloat], c.figure[kPieperFixed], c.figure[kPieperFloat],
              c.figure[kPikFixed], c.figure[kPikFloat]);
  const uint32_t* p = image().report.primitive_cycles;
  std::printf("one call: multiply fixed %u float %u, sin fixed %u float %u, atan2 fixed %u float %u, sqrt fixed %u "
              "float %u, Fixed(double) %u\n",
              p[kMulFixed], p[kMulFloat], p[kSinFixed], p[kSinFloat], p[kAtan2Fixed], p[kAtan2Float], p[kSqrtFixed],
              p[kSqrtFloat], p[kFromDouble]);
  for (int f = 0; f < kFigures; ++f) {
    EXPECT_GT(c.figure[f], 100) << "figure " << f << " was not measured";
    EXPECT_LT(c.figure[f], 400000) << "figure " << f;
  }
  // One leg's Pieper IK within a 10 ms cycle of the walking engine in
  // either format, float within a third of it.
  EXPECT_LT(c.figure[kPieperFixed], 160000);
  EXPECT_LT(c.figure[kPieperFloat], 160000 / 3);
  // PIK is sums and halvings: integer adds beat float's.
  EXPECT_LT(c.figure[kPikFixed], c.figure[kPikFloat]);
  // A fixed-point multiply is a 32x32->64 product and a shift.
  EXPECT_LT(p[kMulFixed], 600u);
}

}  // namespace
