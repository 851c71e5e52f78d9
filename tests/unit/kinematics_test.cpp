// cm5_os/walk's kinematics against Eigen references and against each other:
// the D-H chains of table 6.1 and of the simulated leg (eq. 6.11-6.13), the
// closed-form Pieper inverse (6.4), the numeric inverses (6.3) and PIK (6.1).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>

#include "cm5_os/walk/dh.hpp"
#include "cm5_os/walk/numeric_ik.hpp"
#include "cm5_os/walk/pieper.hpp"
#include "cm5_os/walk/pik.hpp"
#include "support/leg_samples.hpp"

namespace {

using leg_samples::random_step;
using walk::Pose;
using walk::Side;
using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

Isometry3d to_eigen(const Pose<double>& p) {
  Isometry3d t = Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = p.R[i][j];
    t.translation()(i) = p.p[i];
  }
  return t;
}

double rotation_error(const Isometry3d& a, const Isometry3d& b) {
  return AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// The reference D-H chain, typed again from table 6.1 (mm, degrees) and
// composed of Eigen's elementary transforms (eq. 6.7-6.10).
struct RefRow {
  double r, theta, d, alpha;
};
const RefRow kRefLeft[14] = {{35, -90, 0, 90},   {0, 90, 0, -90},   {43, 0, 96, 90},    {-10, -90, 0, 90},
                             {-111, 90, 0, -90}, {0, 90, 0, -90},   {-65, 0, 0, 180},   {65, 180, 0, 90},
                             {0, -90, 0, -90},   {111, -90, 0, -90}, {10, -90, 96, -90}, {-43, 0, 0, 90},
                             {0, 90, 0, 90},     {35, 0, 0, 90}};

Isometry3d ref_chain(Side stance, const double* q, int rows) {
  Isometry3d t = Isometry3d::Identity();
  int joint = 0;
  for (int i = 0; i < rows; ++i) {
    RefRow row = kRefLeft[i];
    bool lateral = i == 3 || i == 6 || i == 7 || i == 10;  // the columns differ here
    if (stance == Side::kRight && lateral) row.r = -row.r;
    bool fixed = i == 0 || i == 13;
    double theta = row.theta * kDeg + (fixed ? 0.0 : q[joint++]);
    t = t * Eigen::Translation3d(0, 0, row.d / 1000) * AngleAxisd(theta, Vector3d::UnitZ()) *
        Eigen::Translation3d(row.r / 1000, 0, 0) * AngleAxisd(row.alpha * kDeg, Vector3d::UnitX());
  }
  return t;
}

// The simulated leg as robot_model.cpp builds it (not D-H): the hip at
// (0, +-65 mm, 0) below the pelvis centre, yaw z, roll x, pitch y, two
// knees y, ankle pitch y, ankle roll x, links straight down.
Isometry3d ref_leg(Side side, const double servo[7]) {
  const double s = side == Side::kLeft ? 1 : -1;
  auto rx = [](double a) { return Isometry3d(AngleAxisd(a, Vector3d::UnitX())); };
  auto ry = [](double a) { return Isometry3d(AngleAxisd(a, Vector3d::UnitY())); };
  auto rz = [](double a) { return Isometry3d(AngleAxisd(a, Vector3d::UnitZ())); };
  auto down = [](double l) { return Isometry3d(Eigen::Translation3d(0, 0, -l)); };
  return Isometry3d(Eigen::Translation3d(0, s * 0.065, 0)) * rz(servo[0]) * rx(servo[1]) * ry(servo[2]) *
         down(0.111) * ry(servo[3]) * down(0.043) * ry(servo[4]) * down(0.096) * ry(servo[5]) * rx(servo[6]) *
         down(0.035);
}

// Random joints in the workspace the walk uses (inside the servo limits of
// robot_model.cpp), the knee bent at least 0.05 rad.
void random_leg(std::mt19937& rng, double q[6]) {
  std::uniform_real_distribution<double> u(0, 1);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  q[walk::kHipYaw] = in(-0.8, 0.8);
  q[walk::kHipRoll] = in(-0.4, 0.4);
  q[walk::kHipPitch] = in(-1.2, 0.5);
  q[walk::kKnee] = in(0.05, 2.0);
  q[walk::kAnklePitch] = in(-0.8, 0.8);
  q[walk::kAnkleRoll] = in(-0.4, 0.4);
}

TEST(KinematicsDh, Table61MatchesEigenForBothStanceLegs) {
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  double worst = 0, worst_rot = 0;
  for (Side stance : {Side::kLeft, Side::kRight}) {
    for (int n = 0; n < 500; ++n) {
      double q[12];
      for (double& v : q) v = u(rng);
      Pose<double> swf, com;
      walk::table61_swing_foot(stance, q, swf);  // eq. 6.13
      walk::table61_com(stance, q, com);         // eq. 6.12
      Isometry3d ref_swf = ref_chain(stance, q, 14), ref_com = ref_chain(stance, q, 7);
      worst = std::max({worst, (to_eigen(swf).translation() - ref_swf.translation()).norm(),
                        (to_eigen(com).translation() - ref_com.translation()).norm()});
      worst_rot = std::max({worst_rot, (to_eigen(swf).linear() - ref_swf.linear()).norm(),
                            (to_eigen(com).linear() - ref_com.linear()).norm()});
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_rot, 1e-9);
}

TEST(KinematicsDh, Table61SwingFootIsTheComTimesTheSwingRows) {
  // Eq. 6.14: SWF = COM T8^7 .. T14^13, the swing leg's rows after the COM.
  std::mt19937 rng(614);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  double worst = 0;
  for (Side stance : {Side::kLeft, Side::kRight}) {
    for (int n = 0; n < 100; ++n) {
      double q[12];
      for (double& v : q) v = u(rng);
      Pose<double> swf, com, swing_rows, product;
      walk::table61_swing_foot(stance, q, swf);
      walk::table61_com(stance, q, com);
      walk::dh_chain(walk::table61(stance) + 7, 7, q + 6, swing_rows);
      walk::pose_compose(com, swing_rows, product);
      worst = std::max(worst, (to_eigen(product).matrix() - to_eigen(swf).matrix()).norm());
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(KinematicsDh, LegChainMatchesTheSimulatedRobot) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  double worst = 0, worst_rot = 0;
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (int n = 0; n < 500; ++n) {
      double servo[7];
      for (double& v : servo) v = u(rng);
      Pose<double> foot;
      walk::leg_fk_servos(side, servo, foot);
      Isometry3d ref = ref_leg(side, servo);
      worst = std::max(worst, (to_eigen(foot).translation() - ref.translation()).norm());
      worst_rot = std::max(worst_rot, (to_eigen(foot).linear() - ref.linear()).norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_rot, 1e-9);
}

TEST(KinematicsDh, ZeroPoseStandsStraightUnderTheHip) {
  double q[6] = {};
  Pose<double> foot;
  walk::leg_fk(Side::kRight, q, foot);
  EXPECT_NEAR(foot.p[0], 0.0, 1e-12);
  EXPECT_NEAR(foot.p[1], -0.065, 1e-12);
  EXPECT_NEAR(foot.p[2], -0.285, 1e-12);  // 111 + 43 + 96 + 35 mm
  EXPECT_LT((to_eigen(foot).linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(KinematicsPieper, RoundTripsOverTheWorkspace) {
  std::mt19937 rng(64);
  double worst_p = 0, worst_r = 0, worst_q = 0;
  int solved = 0;
  const int kPoses = 4000;
  for (int n = 0; n < kPoses; ++n) {
    Side side = n % 2 ? Side::kLeft : Side::kRight;
    double q[6], back[6];
    random_leg(rng, q);
    Pose<double> target, again;
    walk::leg_fk(side, q, target);
    ASSERT_EQ(walk::pieper_leg(side, target, back), walk::IkStatus::kOk);
    ++solved;
    walk::leg_fk(side, back, again);
    worst_p = std::max(worst_p, (to_eigen(again).translation() - to_eigen(target).translation()).norm());
    worst_r = std::max(worst_r, rotation_error(to_eigen(again), to_eigen(target)));
    // The branch: the knee bends forward of the leg line, as it was set, and
    // every joint comes back as it was.
    for (int j = 0; j < 6; ++j) worst_q = std::max(worst_q, std::fabs(back[j] - q[j]));
  }
  EXPECT_EQ(solved, kPoses);
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LT(worst_r, 1e-6);
  EXPECT_LT(worst_q, 1e-6);
  std::printf("pieper: %d poses, worst position %.3g m, orientation %.3g rad, joint %.3g rad\n", kPoses, worst_p,
              worst_r, worst_q);
}

TEST(KinematicsPieper, FloatRoundTripIsWithinATenthOfAMillimetre) {
  std::mt19937 rng(128);
  float worst = 0;
  for (int n = 0; n < 1000; ++n) {
    double qd[6];
    random_leg(rng, qd);
    float q[6], back[6];
    for (int j = 0; j < 6; ++j) q[j] = static_cast<float>(qd[j]);
    Pose<float> target, again;
    walk::leg_fk(Side::kLeft, q, target);
    ASSERT_EQ(walk::pieper_leg(Side::kLeft, target, back), walk::IkStatus::kOk);
    walk::leg_fk(Side::kLeft, back, again);
    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::fabs(again.p[i] - target.p[i]));
  }
  EXPECT_LT(worst, 1e-4f);
}

TEST(KinematicsPieper, KneeCandidatesFromTheDistance) {
  const walk::LegGeometry& g = walk::kFumanoid2009Leg;
  double knee = -1;
  // Stretched: 250 mm from hip to ankle, knee 0.
  ASSERT_TRUE(walk::knee_from_distance(0.250, g, knee));
  EXPECT_NEAR(knee, 0.0, 1e-6);
  // The distance of a 1 rad knee gives 1 rad back (the larger root).
  ASSERT_TRUE(walk::knee_from_distance(walk::pik_leg_length(0.5), g, knee));
  EXPECT_NEAR(knee, 1.0, 1e-12);
  // The other root of the quadratic in cos(knee/2) lies below the vertex
  // -b(a+c)/(4ac) = -0.2088: a leg folded more than 204 degrees.
  const double a = g.thigh, b = g.knee_link, c = g.shank;
  EXPECT_NEAR(-b * (a + c) / (4 * a * c), -0.20885, 1e-4);
  EXPECT_FALSE(walk::knee_from_distance(0.2501, g, knee));
}

TEST(KinematicsPieper, UnreachableTargetsAreReported) {
  double q[6] = {9, 9, 9, 9, 9, 9};
  Pose<double> foot;
  double zero[6] = {};
  walk::leg_fk(Side::kLeft, zero, foot);
  foot.p[2] -= 0.001;  // one mm beyond the stretched leg
  EXPECT_EQ(walk::pieper_leg(Side::kLeft, foot, q), walk::IkStatus::kUnreachable);
  foot.p[2] = -0.0351;  // the ankle at the hip: nearer than the folded leg
  foot.p[1] = 0.065;
  EXPECT_EQ(walk::pieper_leg(Side::kLeft, foot, q), walk::IkStatus::kUnreachable);
  for (double v : q) EXPECT_EQ(v, 9.0);  // untouched
  walk::NumericIkResult<double> r = walk::numeric_ik(walk::NumericMethod::kDampedPseudoInverse, Side::kLeft, foot, q);
  EXPECT_EQ(r.status, walk::IkStatus::kUnreachable);
  EXPECT_EQ(r.iterations, 0);
}

TEST(KinematicsNumeric, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(20);
  double worst = 0;
  for (int n = 0; n < 50; ++n) {
    double q[6];
    random_leg(rng, q);
    double jac[6][6];
    walk::leg_jacobian(Side::kRight, q, jac);
    Pose<double> base;
    walk::leg_fk(Side::kRight, q, base);
    for (int j = 0; j < 6; ++j) {
      const double h = 1e-6;
      double qp[6], qm[6];
      for (int k = 0; k < 6; ++k) qp[k] = qm[k] = q[k];
      qp[j] += h;
      qm[j] -= h;
      Pose<double> fp, fm;
      walk::leg_fk(Side::kRight, qp, fp);
      walk::leg_fk(Side::kRight, qm, fm);
      double ep[6], em[6];
      walk::pose_error(base, fp, ep);
      walk::pose_error(base, fm, em);
      for (int r = 0; r < 6; ++r) worst = std::max(worst, std::fabs((ep[r] - em[r]) / (2 * h) - jac[r][j]));
    }
  }
  EXPECT_LT(worst, 1e-6);
}

void check_method(walk::NumericMethod method, const char* name, int cap) {
  std::mt19937 rng(33);
  walk::NumericIkOptions<double> options;
  options.max_iterations = static_cast<uint16_t>(cap);
  int converged = 0, total_iterations = 0, worst_iterations = 0;
  double worst_p = 0;
  const int kTargets = 200;
  for (int n = 0; n < kTargets; ++n) {
    double truth[6], q[6];
    random_step(rng, truth);
    Pose<double> target, reached;
    walk::leg_fk(Side::kLeft, truth, target);
    walk::walking_crouch(q);
    walk::NumericIkResult<double> r = walk::numeric_ik(method, Side::kLeft, target, q, options);
    walk::leg_fk(Side::kLeft, q, reached);
    if (r.status == walk::IkStatus::kOk) ++converged;
    total_iterations += r.iterations;
    worst_iterations = std::max(worst_iterations, static_cast<int>(r.iterations));
    worst_p = std::max(worst_p, (to_eigen(reached).translation() - to_eigen(target).translation()).norm());
    // Same pose as Pieper's solution of the same target.
    double closed[6];
    ASSERT_EQ(walk::pieper_leg(Side::kLeft, target, closed), walk::IkStatus::kOk);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(q[j], closed[j], 1e-2) << name << " target " << n << " joint " << j;
  }
  std::printf("%s: %d/%d converged, mean %.1f iterations, worst %d, worst position %.3g m\n", name, converged,
              kTargets, double(total_iterations) / kTargets, worst_iterations, worst_p);
  EXPECT_EQ(converged, kTargets);
  EXPECT_LT(worst_p, 1e-4);
}

TEST(KinematicsNumeric, DampedPseudoInverseReachesThePosesWithinACap) {
  check_method(walk::NumericMethod::kDampedPseudoInverse, "pseudo-inverse (DLS)", 50);
}

TEST(KinematicsNumeric, JacobianTransposeReachesThePosesWithinACap) {
  check_method(walk::NumericMethod::kJacobianTranspose, "Jacobian transpose", 20000);
}

TEST(KinematicsNumeric, StraightLegSingularityGivesNoNanAndBoundedSteps) {
  // From the straight leg (the Jacobian has no vertical row) towards a foot
  // 5 mm higher and 5 mm forward, and towards the stretched leg itself from a
  // crouch: no NaN, no step beyond the cap.
  for (walk::NumericMethod method :
       {walk::NumericMethod::kDampedPseudoInverse, walk::NumericMethod::kJacobianTranspose}) {
    double q[6] = {}, straight[6] = {};
    Pose<double> target;
    walk::leg_fk(Side::kRight, straight, target);
    target.p[2] += 0.005;
    target.p[0] += 0.005;
    walk::NumericIkOptions<double> options;
    options.max_iterations = 3000;
    walk::NumericIkResult<double> r = walk::numeric_ik(method, Side::kRight, target, q, options);
    for (double v : q) EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(r.largest_step_rad, options.max_step + 1e-12);
    EXPECT_TRUE(std::isfinite(r.position_error_m));

    walk::leg_fk(Side::kRight, straight, target);
    target.p[2] += 1e-4;  // 0.1 mm short of stretched
    walk::walking_crouch(q);
    r = walk::numeric_ik(method, Side::kRight, target, q, options);
    for (double v : q) EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(r.largest_step_rad, options.max_step + 1e-12);
    EXPECT_LT(r.position_error_m, 1e-3);
    std::printf("near straight: method %d status %d after %d iterations, error %.3g m, knee %.4f\n",
                static_cast<int>(method), static_cast<int>(r.status), r.iterations, r.position_error_m, q[walk::kKnee]);
  }
}

TEST(KinematicsPik, LegParametersRoundTrip) {
  std::mt19937 rng(65);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int n = 0; n < 200; ++n) {
    walk::LegPik<double> p{u(rng) + 0.5, u(rng), u(rng), u(rng), u(rng), u(rng)}, back;
    double q[6], again[6];
    walk::pik_to_joints(p, q);
    walk::joints_to_pik(q, back);
    EXPECT_NEAR(back.shortening, p.shortening, 1e-12);
    EXPECT_NEAR(back.leg_pitch, p.leg_pitch, 1e-12);
    EXPECT_NEAR(back.leg_roll, p.leg_roll, 1e-12);
    EXPECT_NEAR(back.foot_pitch, p.foot_pitch, 1e-12);
    EXPECT_NEAR(back.foot_roll, p.foot_roll, 1e-12);
    EXPECT_NEAR(back.hip_yaw, p.hip_yaw, 1e-12);
    walk::pik_to_joints(back, again);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(again[j], q[j], 1e-12);
  }
}

TEST(KinematicsPik, ShorteningKeepsTheFootLevelAndSetsTheLegLength) {
  for (double l : {0.0, 0.2, 0.5, 0.8}) {
    walk::LegPik<double> p{l, 0, 0, 0, 0, 0};
    double q[6];
    walk::pik_to_joints(p, q);
    EXPECT_NEAR(q[walk::kKnee], 2 * l, 1e-12);
    Pose<double> foot;
    walk::leg_fk(Side::kLeft, q, foot);
    EXPECT_LT((to_eigen(foot).linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);  // sole level
    Vector3d ankle = to_eigen(foot).translation() + Vector3d(0, 0, 0.035);
    EXPECT_NEAR((ankle - Vector3d(0, 0.065, 0)).norm(), walk::pik_leg_length(l), 1e-12);
    // Thigh (111) and the knee link + shank (139) differ, so the foot drifts
    // from under the hip as the leg shortens: the superposition 6.1 warns of.
    EXPECT_LT(std::fabs(foot.p[0]), 0.025);
  }
  EXPECT_NEAR(walk::pik_leg_length(0.0), 0.250, 1e-12);
}

TEST(KinematicsPik, Eq65MovesTheJointsTheThesisNames) {
  double s0[12] = {}, joints[12];
  double swing[8] = {0.1, 0, 0, 0, 0, 0, 0, 0};  // SwingLegLength: the left leg (right standing)
  walk::pik_eq65(swing, s0, joints);
  EXPECT_DOUBLE_EQ(joints[5], 0.1);   // LeftHipPitch
  EXPECT_DOUBLE_EQ(joints[7], 0.2);   // LeftKnee, twice
  EXPECT_DOUBLE_EQ(joints[9], -0.1);  // LeftAnklePitch
  double rotation[8] = {0, 0, 0, 0, 0, 0, 0.3, 0};  // BodyRotation: both hip yaws, opposite signs
  walk::pik_eq65(rotation, s0, joints);
  EXPECT_DOUBLE_EQ(joints[0], -0.3);
  EXPECT_DOUBLE_EQ(joints[1], 0.3);
  int nonzero = 0;
  for (double v : joints) nonzero += v != 0;
  EXPECT_EQ(nonzero, 2);
}

}  // namespace
