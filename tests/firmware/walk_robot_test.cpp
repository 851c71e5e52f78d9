// The walking engine on the simulated fumanoid2009 (robot_sim --controller
// walk): every joint driven over the bus by servo_fw, the engine fed back by
// the present positions it reads, the feet board and the IMU board. A few
// simulated seconds each: forward, sideways, turning, a push from the side,
// and the command line's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "host/sim/options.hpp"
#include "host/sim/robot_run.hpp"

namespace {

host::Options walk(double vx, double vy, double vyaw, double duration) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.controller = "walk";
  o.vx = vx;
  o.vy = vy;
  o.vyaw = vyaw;
  o.duration_s = duration;
  o.start[2] = 45;  // as robot_sim's default for the walk: no ball in the way
  return o;
}

// A push in the robot's own frame at time_s (--push T:X,Y,0:robot): x
// from behind (+) or the front (-), y to its left (+) or right (-).
void push_robot(host::Options& o, double time_s, double x_ns, double y_ns) {
  host::PushSpec push;
  push.time_s = time_s;
  push.impulse[0] = x_ns;
  push.impulse[1] = y_ns;
  push.robot_frame = true;
  o.pushes.push_back(push);
}

// A push to the robot's left (+) or right (-) along its own y.
void push_sideways(host::Options& o, double time_s, double impulse_ns) { push_robot(o, time_s, 0, impulse_ns); }


TEST(WalkRobot, WalksForwardAtTheCommandedPaceWithoutFalling) {
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(walk(0.3, 0, 0, 8.0), &r), 0);
  EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
  // From 2 s (the crouch and the start) to 8 s, with the 0.75 s ramp to 0.3.
  EXPECT_GT(r.mean_speed_mps, 0.15);
  EXPECT_LT(r.mean_speed_mps, 0.35);
  EXPECT_LT(std::abs(r.mean_lateral_speed_mps), 0.05);
  EXPECT_LT(std::abs(r.mean_yaw_rate_rps), 0.15);
  EXPECT_GT(r.steps, 20u);
  EXPECT_EQ(r.failed_transactions, 0u);  // every READ of a present position answered
}

// Figs. 7.8 and 7.9 (thesis 7.5.1) on the default walk, at 0.45 m/s on seed
// 2: with the step timing open loop (--walk-off sync) the legs exchange on
// the clock, more and more often before the swing foot is down (the step
// not finished: 35 of 59 exchanges), the stance angle at the exchange
// falls further and further behind the reference's (to 30 deg), the COM
// falls behind the feet and the robot goes over backwards (at 18.7 s; seed
// 1 at 19.9 s backwards, seed 3 at 12.6 s forwards); synchronised by the
// swing foot's strike every exchange is at a strike, within 6 deg of the
// reference, the COM within 2 cm of the feet's mean, and it walks on
// (docs/walking.md, "Figures"). The synchronised walk is
// also figs. 7.10's and 7.14's (below).
const host::RobotRunResult& synchronised_fast_walk() {
  static host::RobotRunResult r;
  static bool run = false;
  if (!run) {
    host::Options o = walk(0.45, 0, 0, 20.0);
    o.seed = 2;
    EXPECT_EQ(host::run_robot(o, &r), 0);
    run = true;
  }
  return r;
}

TEST(WalkRobot, OpenLoopItLosesTheSynchronisationAndFallsBackwardsSynchronisedItWalksOn) {
  host::Options open = walk(0.45, 0, 0, 20.0);
  open.seed = 2;
  open.walk_off = "sync";
  host::RobotRunResult a;
  ASSERT_EQ(host::run_robot(open, &a), 0);
  EXPECT_TRUE(a.fell);
  EXPECT_LT(a.fell_pitch_deg, -30.0) << "over backwards (fig. 7.8a)";
  ASSERT_GT(a.step_lengths.size(), 30u);
  EXPECT_GT(a.steps_unlanded * 3, a.step_lengths.size()) << a.steps_unlanded << " exchanges before the strike";
  EXPECT_LT(a.exchange_lag_least_deg, -15.0) << "the body left behind the pattern";
  const host::RobotRunResult& b = synchronised_fast_walk();
  EXPECT_FALSE(b.fell) << "at " << b.fell_at_s << " s";
  ASSERT_GT(b.step_lengths.size(), 40u);
  EXPECT_EQ(b.steps_unlanded, 0u);
  EXPECT_GT(b.exchange_lag_least_deg, -8.0);
  EXPECT_GT(b.com_ahead_least_mm, -30.0) << "the COM kept on the feet (fig. 7.9a)";
}

// Fig. 7.10 (eq. 7.28): on the synchronised walk the ankle's torque
// k_p (theta_ref - theta_s) is positive most of the time (95 %, 3.9 deg of
// offset on average): the stance angle lags the reference and the torque
// pushes the body on, making up the heel strike's loss.
TEST(WalkRobot, TheAnkleTorqueIsPositiveMostOfTheTime) {
  const host::RobotRunResult& r = synchronised_fast_walk();
  EXPECT_GT(r.ankle_torque_positive_share, 0.8);
  EXPECT_GT(r.ankle_torque_mean_deg, 2.0);
}

// Fig. 7.14a (eq. 7.31): the stance leg's length changes in the stance's
// first half, shortened while the lagging body is still behind the
// vertical (to -3.7 mm on seed 2), hardly lengthened (1.3 mm); with the
// control off it does not change at all.
TEST(WalkRobot, TheStanceLegIsShortenedInTheFirstHalfOfTheStance) {
  const host::RobotRunResult& r = synchronised_fast_walk();
  EXPECT_LT(r.stance_change_min_mm, -2.0);
  EXPECT_LT(r.stance_change_max_mm, -0.5 * r.stance_change_min_mm);
  host::Options o = walk(0.3, 0, 0, 4.0);
  o.walk_off = "stance";
  host::RobotRunResult off;
  ASSERT_EQ(host::run_robot(o, &off), 0);
  EXPECT_EQ(off.stance_change_min_mm, 0.0);
  EXPECT_EQ(off.stance_change_max_mm, 0.0);
}

// Fig. 7.12: a burst force, 2 N s along the field's +x at 5 s (from behind
// and the left of the robot walking at 0.3 m/s towards 45 deg), answered by
// eq. 7.29's step length control alone (the catches off, as the walk_push
// scenario): it stays up, but walks on slower and in another direction
// (measured 0.301 -> 0.258 m/s over the 2 s before and after, 16 deg
// turned in the 2 s after).
TEST(WalkRobot, UnderABurstForceTheStepLengthControlKeepsItUpChangingSpeedAndDirection) {
  host::Options o = walk(0.3, 0, 0, 7.5);
  o.walk_set = "sag_tilt=0,catch_tilt=0";
  o.pushes.push_back({5.0, {2.0, 0.0, 0.0}});
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  ASSERT_EQ(r.pushes.size(), 1u);
  const host::RobotRunResult::PushResult& p = r.pushes[0];
  EXPECT_TRUE(p.survived) << "fell at " << r.fell_at_s << " s";
  EXPECT_EQ(r.sag_catches + r.side_catches, 0u);
  EXPECT_GT(p.speed_before_mps, 0.25);
  EXPECT_TRUE(std::fabs(p.speed_after_mps - p.speed_before_mps) > 0.02 || std::fabs(p.turn_after_deg) > 5.0)
      << p.speed_before_mps << " -> " << p.speed_after_mps << " m/s, " << p.turn_after_deg << " deg";
}

TEST(WalkRobot, WalksWithTheEnergyFeedbackStepLengthControl) {
  // Thesis 7.5.3's first variant (fig. 7.11) instead of eq. 7.29: 10 s at
  // 0.3 m/s, no fall, even steps (measured 0.323 m/s, steps 0.103 m, 6 mm
  // from one to the next), and the energy error really moves the landing.
  // On the narrow walk without the lateral catch, where it was measured:
  // with the feet apart the steps are 15.1 mm from one to the next (eq.
  // 7.29's there 4.6 mm), so the even steps hold on the narrow walk only.
  host::Options o = walk(0.3, 0, 0, 10.0);
  o.walk_set = "step_control=energy,width=0,catch_tilt=0";
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
  EXPECT_GT(r.mean_speed_mps, 0.2);
  EXPECT_LT(r.mean_speed_mps, 0.4);
  ASSERT_GT(r.step_lengths.size(), 20u);
  double change = 0;
  for (std::size_t i = 1; i < r.step_lengths.size(); ++i) change += std::fabs(r.step_lengths[i] - r.step_lengths[i - 1]);
  EXPECT_LT(change / (r.step_lengths.size() - 1), 0.015);
  EXPECT_EQ(r.steps_unlanded, 0u);
}

TEST(WalkRobot, WithAConstantStepTimeTheLegsExchangeBeforeTheSwingFootIsDown) {
  // Fig. 7.13's first deficiency: eq. 7.29 in full with the step time
  // constant (no contact sync) does not guarantee a full step: the legs
  // exchange at phase 1 with the swing foot still in the air (measured 14
  // of 28 steps; 12 and 17 on seeds 2 and 3). With the sync (7.5.1) every
  // exchange is at a strike. (The second, uneven steps, is not reliably
  // reproduced: docs/walking.md's walk_const_step.)
  host::Options open = walk(0.3, 0, 0, 10.0), synced = open;
  open.walk_off = "sync";
  // On the narrow walk (width=0,catch_tilt=0, the walk_const_step
  // scenario): with the feet apart the swing foot is down before phase 1
  // and 1 of the open walk's 28 exchanges is unlanded.
  open.walk_set = synced.walk_set = "step_gain=1,width=0,catch_tilt=0";
  host::RobotRunResult a, b;
  ASSERT_EQ(host::run_robot(open, &a), 0);
  ASSERT_EQ(host::run_robot(synced, &b), 0);
  EXPECT_FALSE(a.fell);
  EXPECT_FALSE(b.fell);
  ASSERT_GT(a.step_lengths.size(), 20u);
  EXPECT_GT(a.steps_unlanded, 8u);
  EXPECT_EQ(b.steps_unlanded, 0u);
}

TEST(WalkRobot, WalksSidewaysToTheLeftAndToTheRight) {
  for (double vy : {0.1, -0.1}) {
    host::RobotRunResult r;
    ASSERT_EQ(host::run_robot(walk(0, vy, 0, 8.0), &r), 0);
    EXPECT_FALSE(r.fell) << vy << " at " << r.fell_at_s << " s";
    EXPECT_GT(r.mean_lateral_speed_mps * (vy > 0 ? 1 : -1), 0.04) << vy;
    EXPECT_LT(std::abs(r.mean_speed_mps), 0.05) << vy;
  }
}

TEST(WalkRobot, TurnsOnTheSpot) {
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(walk(0, 0, 0.6, 8.0), &r), 0);
  EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
  EXPECT_GT(r.mean_yaw_rate_rps, 0.3);
  EXPECT_LT(r.mean_yaw_rate_rps, 0.8);
}

TEST(WalkRobot, SurvivesAPushFromTheSideWhileWalking) {
  host::Options o = walk(0.2, 0, 0, 8.0);
  o.pushes.push_back({5.0, {0.0, -2.0, 0.0}});  // 2 N s to the right: the trunk at 0.45 m/s
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_TRUE(r.pushes[0].survived) << "fell at " << r.fell_at_s << " s";
  EXPECT_DOUBLE_EQ(r.pushes[0].impulse_ns, 2.0);
  EXPECT_GT(r.pushes[0].max_tilt_deg, 2.0);  // it was a push
}

TEST(WalkRobot, SurvivesASidePushAlongItsOwnHeading) {
  // --push T:F:robot: 2 N s to the robot's right (its own y, not the
  // field's) at 5 s, in a left stance: the right swing foot catches it.
  host::Options o = walk(0.3, 0, 0, 7.0);
  push_sideways(o, 5.0, -2.0);
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_TRUE(r.pushes[0].survived) << "fell at " << r.fell_at_s << " s";
  EXPECT_GT(r.pushes[0].max_tilt_deg, 5.0);  // it was a push
}

TEST(WalkRobot, TheUprightLandingCatchesASidePushFromTheRight) {
  // The push reflex (--walk-set upright=0.5,push_tilt=0.14, off by
  // default): 2 N s to the robot's left at 5.4 s, the trunk tilted past
  // 8 deg, the swing foot lands upright by the IMU's tilt and holds it.
  host::Options o = walk(0.3, 0, 0, 7.5);
  o.walk_set = "upright=0.5,push_tilt=0.14";
  push_sideways(o, 5.4, 2.0);
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_TRUE(r.pushes[0].survived) << "fell at " << r.fell_at_s << " s";
  EXPECT_GT(r.pushes[0].max_tilt_deg, 8.0);  // past push_tilt: the reflex was on
}

// The side push recovery, on by default (docs/walking.md): the feet apart
// (width 0.15 rad, fig. 8.1's opening angle) and the lateral catch. 2 N s
// to the robot's left in a left stance (towards the stance foot: the
// narrow walk's hardest side) and to its right, at 0.3 m/s; without them
// and the sagittal catch (width=0,catch_tilt=0,sag_tilt=0, the defaults
// before them) the robot falls under both.
host::RobotRunResult pushed_sideways(const std::string& walk_set, double time_s, double impulse_ns) {
  host::Options o = walk(0.3, 0, 0, 7.5);
  o.walk_set = walk_set;
  push_sideways(o, time_s, impulse_ns);
  host::RobotRunResult r;
  EXPECT_EQ(host::run_robot(o, &r), 0);
  EXPECT_EQ(r.pushes.size(), 1u);
  return r;
}

TEST(WalkRobot, TheDefaultsSurviveSidePushesTheNarrowWalkWithoutTheCatchDoesNot) {
  for (double impulse : {2.0, -2.0}) {
    const double t = impulse > 0 ? 5.05 : 5.15;  // both in the left stance from 5.0 s
    host::RobotRunResult narrow = pushed_sideways("width=0,catch_tilt=0,sag_tilt=0", t, impulse);
    EXPECT_TRUE(narrow.fell) << impulse << " N s: the narrow walk without the catch falls";
    EXPECT_GE(narrow.fell_at_s, t);
    host::RobotRunResult r = pushed_sideways("", t, impulse);
    ASSERT_EQ(r.pushes.size(), 1u);
    EXPECT_TRUE(r.pushes[0].survived) << impulse << " N s at " << t << " s: fell at " << r.fell_at_s << " s";
    EXPECT_GT(r.pushes[0].max_tilt_deg, 5.0);  // it was a push
  }
}

// The delayed heel strike (catch_delay, thesis 8.3.1; docs/walking.md):
// 2 N s to the robot's left at 5.0 s, in a left stance at phase 0.44
// (towards the stance foot). The trunk rolls 0.19 rad, under catch_tilt,
// and the right swing sole is not down at the step's end; exchanged at the
// sync's max_wait (catch_delay=0,catch_wait=0, the defaults before) the
// legs lift the loaded left foot and the robot falls (6.7 s); caught, the
// step waits for the strike and the left leg steps out after it.
TEST(WalkRobot, TheDelayedHeelStrikeCatchesAPushTowardsTheStanceFoot) {
  host::RobotRunResult before = pushed_sideways("catch_delay=0,catch_wait=0", 5.0, 2.0);
  EXPECT_TRUE(before.fell) << "exchanged at max_wait it falls";
  EXPECT_GE(before.fell_at_s, 5.0);
  host::RobotRunResult r = pushed_sideways("", 5.0, 2.0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_TRUE(r.pushes[0].survived) << "fell at " << r.fell_at_s << " s";
  EXPECT_GT(r.pushes[0].max_tilt_deg, 5.0);  // it was a push
  EXPECT_GE(r.side_catches, 1u) << "the delayed strike caught";
}

// The sagittal catch with the absolute trigger it had before (--walk-set
// sag_learn=0,sag_tilt=0.33,sag_lead=0.15: the pitch ahead itself past 0.33 rad;
// docs/walking.md): 2 N s from the front (along the robot's -x) at 0.3
// m/s, a spike in a left stance at 5.1 s and at 5.0 s at the step's
// start; without the catch the robot falls under both (from the front it
// never stood).
TEST(WalkRobot, TheSagittalCatchSurvivesAPushFromTheFrontTheDefaultsDoNot) {
  // On the narrow walk without the lateral catch (the defaults before it,
  // which fall under both; the feet apart survive the one at 5.1 s).
  const char* kNarrow = "width=0,catch_tilt=0,sag_tilt=0";
  const char* kSag = "width=0,catch_tilt=0,sag_learn=0,sag_tilt=0.33,sag_lead=0.15,sag_clearance=0,sag_gain=0.5,sag_hold=0.25,sag_pitch=0.5";
  for (double t : {5.0, 5.1}) {
    for (const char* walk_set : {kNarrow, kSag}) {
      host::Options o = walk(0.3, 0, 0, 7.5);
      o.walk_set = walk_set;
      push_robot(o, t, -2.0, 0);
      host::RobotRunResult r;
      ASSERT_EQ(host::run_robot(o, &r), 0);
      ASSERT_EQ(r.pushes.size(), 1u);
      if (walk_set == kNarrow) {
        EXPECT_TRUE(r.fell) << "at " << t << " s: the narrow walk falls";
        EXPECT_GE(r.fell_at_s, t);
      } else {
        EXPECT_TRUE(r.pushes[0].survived) << "at " << t << " s: fell at " << r.fell_at_s << " s";
        EXPECT_GT(r.pushes[0].max_tilt_deg, 5.0);  // it was a push
      }
    }
  }
}

// The sagittal catch on by default, its trigger the pitch's deviation from
// the walk's own course at that phase of the step (learned over the last
// steps): at 0.45 m/s, where the walk's own pitching reached the absolute
// trigger's level (sag_learn=0,sag_tilt=0.33,sag_lead=0.15 fell on seed 3), it takes no
// catch in 20 s, nor does the lateral one; and 2 N s from the front at
// 5.0 s, at 0.3 m/s in a left stance at phase 0.44, which the defaults
// before it fell under (sag_tilt=0), is caught and survived.
TEST(WalkRobot, TheSagittalCatchIsOnByDefaultTakesNoStepOfTheFastWalkAndAPushFromTheFront) {
  host::RobotRunResult fast;
  ASSERT_EQ(host::run_robot(walk(0.45, 0, 0, 20.0), &fast), 0);
  EXPECT_FALSE(fast.fell) << "at " << fast.fell_at_s << " s";
  EXPECT_GT(fast.mean_speed_mps, 0.35);
  EXPECT_EQ(fast.sag_catches, 0u) << "no catch of the walk's own pitching";
  EXPECT_EQ(fast.side_catches, 0u);
  for (const char* walk_set : {"sag_tilt=0", ""}) {
    host::Options o = walk(0.3, 0, 0, 7.5);
    o.walk_set = walk_set;
    push_robot(o, 5.0, -2.0, 0);
    host::RobotRunResult r;
    ASSERT_EQ(host::run_robot(o, &r), 0);
    ASSERT_EQ(r.pushes.size(), 1u);
    if (*walk_set) {
      EXPECT_TRUE(r.fell) << "without the catch the push fells it";
      EXPECT_GE(r.fell_at_s, 5.0);
      EXPECT_EQ(r.sag_catches, 0u);
    } else {
      EXPECT_TRUE(r.pushes[0].survived) << "fell at " << r.fell_at_s << " s";
      EXPECT_GE(r.sag_catches, 1u) << "the catch took it";
      EXPECT_GT(r.pushes[0].max_tilt_deg, 5.0);  // it was a push
    }
  }
}

// A push from the front held for three steps (sag_steps_back 3): 2 N s
// along the robot's -x at 0.3 m/s, seed 2, at 5.0 s (a left stance at
// phase 0.52) and 5.35 s (a right stance at phase 0.70): caught for two
// steps (sag_steps_back=2, as before) the COM drifts on behind the feet
// and the robot falls 2 s later (7.1 s); caught for three it walks on.
TEST(WalkRobot, APushFromTheFrontCaughtForThreeStepsSurvivesTwoDoNot) {
  for (double t : {5.0, 5.35}) {
    for (const char* walk_set : {"sag_steps_back=2", ""}) {
      host::Options o = walk(0.3, 0, 0, 8.0);
      o.seed = 2;
      o.walk_set = walk_set;
      push_robot(o, t, -2.0, 0);
      host::RobotRunResult r;
      ASSERT_EQ(host::run_robot(o, &r), 0);
      ASSERT_EQ(r.pushes.size(), 1u);
      EXPECT_GE(r.sag_catches, 1u) << "at " << t << " s: the catch took it";
      if (*walk_set) {
        EXPECT_TRUE(r.fell) << "at " << t << " s: caught for two steps it falls";
        EXPECT_GE(r.fell_at_s, t);
      } else {
        EXPECT_TRUE(r.pushes[0].survived) << "at " << t << " s: fell at " << r.fell_at_s << " s";
        EXPECT_GT(r.pushes[0].max_tilt_deg, 5.0);  // it was a push
      }
    }
  }
}

TEST(WalkRobot, WithoutTheGyroTermsTheSameSidePushFellsIt) {
  // The walk's push rule is what saves it: with the gyro terms off the
  // walk itself holds at 0.2 m/s, but not through the same push.
  host::Options o = walk(0.2, 0, 0, 8.0);
  o.walk_off = "gyro";
  host::RobotRunResult calm;
  ASSERT_EQ(host::run_robot(o, &calm), 0);
  EXPECT_FALSE(calm.fell) << "without a push, at " << calm.fell_at_s << " s";
  o.pushes.push_back({5.0, {0.0, -2.0, 0.0}});
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  ASSERT_EQ(r.pushes.size(), 1u);
  EXPECT_FALSE(r.pushes[0].survived);
  EXPECT_GE(r.fell_at_s, 5.0);
}

TEST(WalkRobot, WithoutTorqueTheSamePushFellsIt) {
  // The push is one that matters: the robot that stands stiffly without
  // walking (the script's stand) goes over under twice it.
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.script = "stand";
  o.duration_s = 5.0;
  o.pushes.push_back({2.0, {0.0, 4.0, 0.0}});
  host::RobotRunResult r;
  ASSERT_EQ(host::run_robot(o, &r), 0);
  EXPECT_TRUE(r.fell);
}

TEST(WalkRobot, BadWalkOptionsAreRefusedClearly) {
  host::Options o = walk(0.2, 0, 0, 1.0);
  o.walk_off = "sync,bogus";
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("--walk-off 'bogus'"), std::string::npos);
  o.walk_off.clear();
  o.walk_set = "step_period=abc";
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("step_period=abc"), std::string::npos);
  o.walk_set = "step_control=1";  // energy or angle
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("step_control is energy"), std::string::npos);
  o.walk_set = "width=0.5";  // rad: the feet 30 cm further apart
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("width must be 0 to 0.3 rad"), std::string::npos);
  o.walk_set = "catch_tilt=-0.1";
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("catch_lead, catch_delay and catch_wait not negative"), std::string::npos);
  o.walk_set = "catch_wait=-0.1";
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("catch_delay and catch_wait not negative"), std::string::npos);
  o.walk_set.clear();
  o.robot = "bioloid2007";  // 6 servos a leg
  testing::internal::CaptureStderr();
  EXPECT_EQ(host::run_robot(o), 1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("legs of 7 servos"), std::string::npos);

  host::Options parsed;
  bool help = false;
  std::string error;
  const char* no_controller[] = {"robot_sim", "--robot", "fumanoid2009", "--vx", "0.3"};
  EXPECT_FALSE(host::parse_options(5, no_controller, parsed, help, error));
  EXPECT_NE(error.find("--controller walk"), std::string::npos);
  const char* too_fast[] = {"robot_sim", "--robot", "fumanoid2009", "--controller", "walk", "--vx", "3"};
  EXPECT_FALSE(host::parse_options(7, too_fast, parsed, help, error));
  EXPECT_NE(error.find("--vx '3'"), std::string::npos);
  const char* fine[] = {"robot_sim", "--robot", "fumanoid2009", "--controller", "walk", "--vx", "0.4", "--vyaw", "-0.5"};
  ASSERT_TRUE(host::parse_options(9, fine, parsed, help, error)) << error;
  EXPECT_DOUBLE_EQ(parsed.vx, 0.4);
  EXPECT_DOUBLE_EQ(parsed.vyaw, -0.5);
}

}  // namespace
