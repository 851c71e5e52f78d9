// cm5_os/walk's walking engine on its own (thesis 7.5, fig. 7.7), with fake
// time: the pattern is continuous and the legs' steps mirror each other,
// foot-contact synchronisation re-locks the steps to the strikes (7.5.1),
// the controllers' rules (7.28, 7.29, 7.31, 8.3.2), the stance angle by
// partial FK and its linear predictor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "cm5_os/walk/walk_engine.hpp"

namespace {

using walk::Side;
constexpr double kDt = 0.01;

struct Sample {
  double t, phase;
  Side stance;
  double joints[2][walk::kLegServos];
};

// Runs the engine for `seconds` with no feedback (no joints, no contacts,
// no IMU) unless `contacts` gives the feet board's bits at time t; with
// `perfect_servos` the last goals come back as the present positions.
template <typename Contacts>
std::vector<Sample> run(walk::WalkEngine<double>& engine, double seconds, Contacts contacts,
                        bool perfect_servos = false) {
  std::vector<Sample> out;
  walk::WalkInput<double> in;
  walk::WalkOutput<double> o{};
  for (int k = 0; k * kDt < seconds; ++k) {
    double t = k * kDt;
    in.contacts = contacts(t, engine.state());
    if (perfect_servos && k > 0) {
      in.joints_valid = true;
      for (int side = 0; side < 2; ++side)
        for (int j = 0; j < walk::kLegServos; ++j) in.joints[side][j] = o.joints[side][j];
    }
    engine.step(in, o);
    Sample s{t, engine.state().phase, engine.state().stance, {}};
    for (int side = 0; side < 2; ++side)
      for (int j = 0; j < walk::kLegServos; ++j) s.joints[side][j] = o.joints[side][j];
    out.push_back(s);
  }
  return out;
}

std::vector<Sample> run(walk::WalkEngine<double>& engine, double seconds) {
  return run(engine, seconds, [](double, const walk::WalkState<double>&) { return uint8_t(0); });
}

walk::WalkParameters<double> open_loop() {
  walk::WalkParameters<double> p;
  p.contact_sync = p.ankle_control = p.step_length_control = p.stance_length_control = p.frontal_limit = false;
  return p;
}

TEST(WalkEngine, StartsStandingStraightCrouchesThenSteps) {
  walk::WalkEngine<double> engine(open_loop());
  engine.set_command({0.3, 0, 0});
  std::vector<Sample> s = run(engine, 6.0);
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < walk::kLegServos; ++j) EXPECT_NEAR(s.front().joints[side][j], 0.0, 0.02) << side << " " << j;
  // At the crouch (walking_crouch: knees 0.8 rad in all) before stepping.
  const Sample& crouched = s[static_cast<std::size_t>(engine.parameters().crouch_time / kDt) + 2];
  EXPECT_NEAR(crouched.joints[0][3] + crouched.joints[0][4], 2 * engine.parameters().crouch, 0.03);
  EXPECT_GT(engine.state().steps, 10u);
  EXPECT_NEAR(engine.state().vx, 0.3, 1e-9);  // the ramp is done
  EXPECT_DOUBLE_EQ(engine.state().gate, 1.0);
}

TEST(WalkEngine, PatternIsContinuousThroughEveryExchangeOfTheLegs) {
  for (double vx : {0.0, 0.2, 0.45}) {
    walk::WalkEngine<double> engine;  // every controller on, early and late exchanges, the goals read back
    engine.set_command({vx, 0.1, 0.3});
    // Strikes at random-looking times: some early, some late.
    int n = 0;
    std::vector<Sample> s = run(
        engine, 8.0,
        [&](double, const walk::WalkState<double>& st) {
          ++n;
          bool down = st.phase > 0.7 + 0.25 * std::sin(n * 0.37);
          return uint8_t(down ? (st.stance == Side::kLeft ? 0xF0 : 0x0F) : 0);
        },
        true);
    double worst = 0;
    for (std::size_t k = 1; k < s.size(); ++k)
      for (int side = 0; side < 2; ++side)
        for (int j = 0; j < walk::kLegServos; ++j)
          worst = std::max(worst, std::fabs(s[k].joints[side][j] - s[k - 1].joints[side][j]));
    // A servo's 10 ms at most: RX-64 at 18 V, 0.157 s / 60 deg = 6.7 rad/s.
    EXPECT_LT(worst, 0.067) << "vx " << vx;
    EXPECT_GT(engine.state().steps, 20u);
  }
}

TEST(WalkEngine, LeftAndRightStepsMirrorEachOther) {
  walk::WalkEngine<double> engine(open_loop());
  engine.set_command({0.3, 0, 0});
  std::vector<Sample> s = run(engine, 8.0);
  // Two consecutive steps in the steady state, the left swing and the
  // right swing: pitch joints (2-5) equal, yaw and roll (0, 1, 6) opposite.
  std::vector<std::size_t> starts;
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s[k].stance != s[k - 1].stance) starts.push_back(k);
  ASSERT_GT(starts.size(), 10u);
  std::size_t i = starts.size() - 4;
  if (s[starts[i]].stance != Side::kRight) ++i;  // a left swing begins
  const std::size_t a = starts[i], b = starts[i + 1], per_step = b - a;
  ASSERT_EQ(starts[i + 2] - b, per_step);
  ASSERT_EQ(s[b].stance, Side::kLeft);
  double worst = 0;
  for (std::size_t k = 0; k < per_step; ++k) {
    const Sample& left_swing = s[a + k];
    const Sample& right_swing = s[b + k];
    for (int j = 0; j < walk::kLegServos; ++j) {
      double sign = (j == 0 || j == 1 || j == 6) ? -1.0 : 1.0;
      worst = std::max(worst, std::fabs(left_swing.joints[0][j] - sign * right_swing.joints[1][j]));
      worst = std::max(worst, std::fabs(left_swing.joints[1][j] - sign * right_swing.joints[0][j]));
    }
  }
  EXPECT_LT(worst, 1e-6);
  // And the swing is a real one: the swing knee bends beyond the stance's.
  const Sample& mid = s[a + per_step / 2];
  EXPECT_GT(mid.joints[0][3] - mid.joints[1][3], 0.05);
}

TEST(WalkEngine, FootContactSynchronisationLocksTheStepsToTheStrikes) {
  // The swing foot strikes every 0.85 T of its step: synchronised, the
  // steps last 0.85 T; open loop they keep T whatever the feet do.
  for (bool sync : {true, false}) {
    walk::WalkParameters<double> p = open_loop();
    p.contact_sync = sync;
    p.sync.min_phase = 0.6;
    walk::WalkEngine<double> engine(p);
    engine.set_command({0.2, 0, 0});
    double step_start = 0;
    Side stance = Side::kLeft;
    std::vector<double> durations;
    const double strike_after = 0.85 * p.step_period;
    run(engine, 8.0, [&](double t, const walk::WalkState<double>& st) {
      if (st.stance != stance) {
        durations.push_back(t - step_start);
        step_start = t;
        stance = st.stance;
      }
      bool down = t - step_start >= strike_after - 1e-9;
      return uint8_t(down ? (st.stance == Side::kLeft ? 0xF0 : 0x0F) : 0);
    });
    ASSERT_GT(durations.size(), 20u);
    double expected = sync ? strike_after + kDt : p.step_period;
    for (std::size_t i = durations.size() - 10; i < durations.size(); ++i)
      EXPECT_NEAR(durations[i], expected, 1.5 * kDt) << (sync ? "synchronised" : "open loop");
  }
}

TEST(WalkEngine, ALateStrikeDelaysTheNextStepUpToTheWait) {
  walk::WalkParameters<double> p = open_loop();
  p.contact_sync = true;
  walk::WalkEngine<double> engine(p);
  engine.set_command({0.2, 0, 0});
  // No strike ever: each step waits max_wait at phase 1, then goes on.
  Side stance = Side::kLeft;
  double step_start = 0;
  std::vector<double> durations;
  run(engine, 8.0, [&](double t, const walk::WalkState<double>& st) {
    if (st.stance != stance) {
      durations.push_back(t - step_start);
      step_start = t;
      stance = st.stance;
    }
    return uint8_t(0);
  });
  ASSERT_GT(durations.size(), 10u);
  EXPECT_NEAR(durations.back(), p.step_period + p.sync.max_wait, 2 * kDt);
  // A scuff (one corner) is not a strike.
  walk::WalkEngine<double> scuffed(p);
  scuffed.set_command({0.2, 0, 0});
  run(scuffed, 8.0, [](double, const walk::WalkState<double>& st) {
    return uint8_t(st.stance == Side::kLeft ? 0x10 : 0x01);
  });
  EXPECT_EQ(scuffed.state().steps, engine.state().steps);
}

TEST(WalkEngine, SidewaysAndTurningStepsLeadWithTheLegOnThatSide) {
  walk::WalkEngine<double> engine(open_loop());
  engine.set_command({0, 0.1, 0.5});
  std::vector<Sample> s = run(engine, 8.0);
  // In the steady state the left hip rolls out further (+) than the right
  // does (-), and its hip yaw opens to the left (+).
  double left_roll = -1, right_roll = 1, left_yaw = -1;
  for (std::size_t k = s.size() - 100; k < s.size(); ++k) {
    left_roll = std::max(left_roll, s[k].joints[0][1]);
    right_roll = std::min(right_roll, s[k].joints[1][1]);
    left_yaw = std::max(left_yaw, s[k].joints[0][0]);
  }
  const double sway = engine.parameters().sway;
  EXPECT_GT(left_roll, sway + 0.05);  // the lead step's roll on top of the shift
  EXPECT_LT(right_roll, -0.05);       // the stance leg under the hips moving left
  EXPECT_NEAR(left_yaw, 0.5 * engine.parameters().step_period, 0.01);
}

// The lateral catch (catch_tilt): the trunk rolled left
// past catch_tilt in a left stance at phase 0.3 (a push towards the stance
// foot); the right swing foot comes down to the crouch at once, its strike
// ends the step long before sync_min_phase, and the next swing leg, the
// left, steps out by catch_step. Off, the same roll and strike change
// nothing. And `width` rolls the legs apart with the soles level.
struct Caught {
  double knee_after;   // the right (swing) leg's knee servo 0.1 s after the roll
  double phase_ended;  // the phase the step ended at
  double left_roll;    // the left leg's hip roll goal at the next step's end (rad)
};
// The lateral catch's runs: synced, the step out alone (no width), at 0.2
// m/s with the IMU's roll fed in.
struct CatchRun {
  walk::WalkEngine<double> engine;
  walk::WalkInput<double> in;
  walk::WalkOutput<double> o{};
  explicit CatchRun(const walk::WalkParameters<double>& p) : engine(synced(p)) {
    engine.set_command({0.2, 0, 0});
    in.imu_valid = true;
  }
  static walk::WalkParameters<double> synced(walk::WalkParameters<double> p) {
    p.contact_sync = true;
    p.width = 0;  // the step out alone
    return p;
  }
};
Caught roll_in_a_left_stance(double catch_tilt) {
  walk::WalkParameters<double> p = open_loop();
  p.catch_tilt = catch_tilt;
  CatchRun run(p);
  walk::WalkEngine<double>& engine = run.engine;
  walk::WalkInput<double>& in = run.in;
  walk::WalkOutput<double>& o = run.o;
  Caught c{0, -1, 0};
  int phase_of_roll = -1;  // cycles since the roll
  for (int k = 0; k < 800; ++k) {
    const walk::WalkState<double>& st = engine.state();
    if (phase_of_roll < 0 && k > 400 && st.stance == Side::kLeft && st.phase > 0.3 && st.phase < 0.34) phase_of_roll = 0;
    const bool rolled = phase_of_roll >= 0 && c.phase_ended < 0;
    in.trunk_roll = rolled ? -0.35 : 0.0;
    in.roll_rate = rolled ? -1.0 : 0.0;
    // The right foot down from 0.03 s after the roll (phase 0.42).
    in.contacts = rolled && phase_of_roll >= 3 ? 0xF0 : 0;
    const double phase = st.phase;
    const Side stance = st.stance;
    engine.step(in, o);
    if (phase_of_roll >= 0) {
      if (phase_of_roll == 10) c.knee_after = o.joints[1][3];
      if (c.phase_ended < 0 && rolled && engine.state().stance != stance) c.phase_ended = phase;
      if (c.phase_ended >= 0 && engine.state().stance == Side::kRight && engine.state().phase > 0.95) {
        c.left_roll = o.joints[0][1];
        break;
      }
      ++phase_of_roll;
    }
    if (phase_of_roll > 60 && c.phase_ended < 0) break;  // not caught
  }
  return c;
}

TEST(WalkEngine, TheLateralCatchPutsTheSwingFootDownAndStepsOut) {
  walk::WalkParameters<double> p;
  const Caught on = roll_in_a_left_stance(0.26);
  EXPECT_NEAR(on.knee_after, p.crouch, 0.02) << "the swing foot down to the crouch, no clearance";
  ASSERT_GE(on.phase_ended, 0.0);
  EXPECT_LT(on.phase_ended, 0.48) << "the strike ended the step before sync_min_phase";
  EXPECT_NEAR(on.left_roll, p.catch_step, 0.03) << "the next swing leg out by catch_step";
  const Caught off = roll_in_a_left_stance(0.0);
  EXPECT_GT(off.knee_after, p.crouch + 0.1) << "off: the swing leg still lifted";
  // Off, the strike ends the step only at sync_min_phase (the phase is the
  // one before the exchange's cycle: 0.59 + 0.037).
  EXPECT_GT(off.phase_ended, p.sync.min_phase - 0.04) << "off: no early end";
  // The same roll short of catch_tilt (0.35 + 0.15 x 1 rad/s ahead) is no push.
  EXPECT_GT(roll_in_a_left_stance(0.6).phase_ended, p.sync.min_phase - 0.04);

  walk::WalkParameters<double> narrow = open_loop(), wide = open_loop();
  narrow.width = 0;
  wide.width = 0.1;
  walk::WalkEngine<double> a(narrow), b(wide);
  a.set_command({0.3, 0, 0});
  b.set_command({0.3, 0, 0});
  std::vector<Sample> sa = run(a, 5.0), sb = run(b, 5.0);
  for (std::size_t k = sa.size() - 50; k < sa.size(); ++k) {
    EXPECT_NEAR(sb[k].joints[0][1] - sa[k].joints[0][1], 0.1, 1e-9);   // left out (+)
    EXPECT_NEAR(sb[k].joints[1][1] - sa[k].joints[1][1], -0.1, 1e-9);  // right out (-)
    for (int side = 0; side < 2; ++side)  // the soles parallel to the pelvis still
      EXPECT_NEAR(sb[k].joints[side][1] + sb[k].joints[side][6], sa[k].joints[side][1] + sa[k].joints[side][6], 1e-9);
  }
}

// The delayed heel strike (catch_delay, thesis 8.3.1): a left stance's
// trunk rolled left by `roll` (below catch_tilt) from phase 0.5 and the
// right swing sole not down at the step's end (a push towards the stance
// foot: the COM has not swung back); it comes down `land_after` s after
// phase 1. Caught, the step waits for that strike (not the sync's
// max_wait: exchanging then lifts the loaded left foot) up to catch_wait,
// and the next swing leg, the left, steps out by catch_step.
struct Delayed {
  double waited;     // s from phase 1 to the legs' exchange
  double left_roll;  // the left leg's hip roll goal at the next step's end (rad)
  int catches;       // the lateral catches counted
};
Delayed delayed_strike(double catch_delay, double roll, double land_after) {
  walk::WalkParameters<double> p = open_loop();
  p.catch_delay = catch_delay;
  CatchRun run(p);
  Delayed d{-1, 0, 0};
  bool pushed = false, exchanged = false;
  double at_one = -1;  // the time the pushed step reached phase 1
  for (int k = 0; k < 900; ++k) {
    const double t = k * kDt;
    const walk::WalkState<double>& st = run.engine.state();
    if (!pushed && k > 400 && st.stance == Side::kLeft && st.phase > 0.5 && st.phase < 0.54) pushed = true;
    const bool rolled = pushed && !exchanged;
    if (rolled && at_one < 0 && st.phase >= 1) at_one = t;
    run.in.trunk_roll = rolled ? -roll : 0.0;
    // Unpushed, each swing sole strikes at phase 0.9; pushed, the right one
    // land_after s after phase 1.
    const uint8_t swing_down = st.stance == Side::kLeft ? 0xF0 : 0x0F;
    if (rolled) run.in.contacts = at_one >= 0 && t - at_one >= land_after - 1e-9 ? 0xF0 : 0;
    else run.in.contacts = st.phase >= 0.9 ? swing_down : 0;
    const Side stance = st.stance;
    run.engine.step(run.in, run.o);
    if (rolled && run.engine.state().stance != stance) {
      exchanged = true;
      d.waited = t - at_one;
    }
    if (exchanged && run.engine.state().stance == Side::kRight && run.engine.state().phase > 0.85) {
      d.left_roll = run.o.joints[0][1];
      break;
    }
  }
  d.catches = run.engine.state().side_catches;
  return d;
}

TEST(WalkEngine, ADelayedHeelStrikeTowardsTheStanceSideWaitsForTheStrikeAndStepsOut) {
  walk::WalkParameters<double> p;
  ASSERT_GT(p.catch_delay, 0.0) << "on by default";
  ASSERT_LT(p.catch_delay + 0.05, p.catch_tilt);
  // Rolled 0.15 rad towards the stance foot (under catch_tilt: the catch
  // itself takes no step), the sole down 0.15 s after phase 1.
  const Delayed on = delayed_strike(p.catch_delay, 0.15, 0.15);
  EXPECT_NEAR(on.waited, 0.15, 0.015) << "the step waited for the strike";
  EXPECT_EQ(on.catches, 1);
  EXPECT_NEAR(on.left_roll, p.catch_step, 0.03) << "the next swing leg out by catch_step";
  // Off (catch_delay 0), or rolled less than catch_delay: the sync's
  // max_wait ends the step without the strike, no step out.
  for (const Delayed& d : {delayed_strike(0, 0.15, 0.15), delayed_strike(p.catch_delay, p.catch_delay - 0.03, 0.15)}) {
    // (The wait's first cycle at phase 1 counts in waited_, one more is the
    // exchange's: the state shows phase 1 two cycles after the engine's.)
    EXPECT_NEAR(d.waited, p.sync.max_wait - 2 * kDt, 0.005) << "exchanged at max_wait";
    EXPECT_EQ(d.catches, 0);
    EXPECT_LT(std::fabs(d.left_roll), 0.1) << "no step out";
  }
  // No strike at all: the wait ends at catch_wait.
  EXPECT_NEAR(delayed_strike(p.catch_delay, 0.15, 10).waited, p.catch_wait - 2 * kDt, 0.005);
}

// The sagittal catch (sag_tilt): the trunk pitched back past sag_tilt in
// a left stance at phase 0.3 (a push from the front): the right swing
// foot's landing goes behind the pattern's -A by the capture point's
// offset and half the trunk's pitch (the world's frame), its lift is cut
// (sag_clearance 0: it comes down), and its strike ends the step long
// before sync_min_phase; off, none of it.
struct SagCaught {
  double landing;      // the swing landing 0.02 s after the pitch (rad, + = back)
  double knee_after;   // the right (swing) leg's knee servo 0.1 s after it
  double phase_ended;  // the phase the step ended at
};
SagCaught pitch_in_a_left_stance(double sag_tilt, double pitch) {
  walk::WalkParameters<double> p = open_loop();
  p.contact_sync = true;
  p.sag_tilt = sag_tilt;  // the other sag_ parameters their defaults (sag_clearance 0)
  walk::WalkEngine<double> engine(p);
  engine.set_command({0.2, 0, 0});
  walk::WalkInput<double> in;
  in.imu_valid = true;
  walk::WalkOutput<double> o{};
  SagCaught c{0, 0, -1};
  int since = -1;  // cycles since the pitch
  for (int k = 0; k < 800; ++k) {
    const walk::WalkState<double>& st = engine.state();
    if (since < 0 && k > 400 && st.stance == Side::kLeft && st.phase > 0.3 && st.phase < 0.34) since = 0;
    const bool pitched = since >= 0 && c.phase_ended < 0;
    in.trunk_pitch = pitched ? pitch : 0.0;
    in.pitch_rate = pitched ? 3 * pitch : 0.0;
    // The right foot down from 0.03 s after the pitch (phase 0.42).
    in.contacts = pitched && since >= 3 ? 0xF0 : 0;
    const double phase = st.phase;
    const Side stance = st.stance;
    engine.step(in, o);
    if (since >= 0) {
      if (since == 2) c.landing = engine.state().swing_landing;  // (the strike comes at 3)
      if (since == 10) c.knee_after = o.joints[1][3];
      if (c.phase_ended < 0 && pitched && engine.state().stance != stance) c.phase_ended = phase;
      ++since;
    }
    if (since > 60) break;
  }
  return c;
}

TEST(WalkEngine, TheSagittalCatchLandsTheSwingFootBehindAndEndsTheStepAtTheStrike) {
  walk::WalkParameters<double> p;
  const SagCaught off = pitch_in_a_left_stance(0.0, -0.2);
  const double a = -off.landing;  // off: the pattern's landing -A (open loop: no eq. 7.29)
  EXPECT_GT(a, 0.08);
  EXPECT_GT(off.knee_after, p.crouch + 0.1) << "off: the swing leg still lifted";
  EXPECT_GT(off.phase_ended, p.sync.min_phase - 0.04) << "off: no early end";
  const SagCaught on = pitch_in_a_left_stance(0.25, -0.2);
  // Pitched back 0.2 rad (0.2 + 0.1 x 0.6 ahead, the course 0): sag_pitch 0.5 of the
  // 0.2 rad of pitch taken off and the capture point's offset behind (no
  // stance angle rate here against the pattern's 2A/T 0.86 rad/s: sag_gain
  // 0.5 x 0.86 rad/s / omega_0 0.15 s, 0.066 rad).
  EXPECT_GT(on.landing, -a + 0.1 + 0.05) << "behind the pattern's landing";
  EXPECT_LT(on.landing, -a + 0.1 + 0.08);
  EXPECT_NEAR(on.knee_after, p.crouch, 0.02) << "the swing foot down to the crouch, no clearance";
  ASSERT_GE(on.phase_ended, 0.0);
  EXPECT_LT(on.phase_ended, 0.48) << "the strike ended the step before sync_min_phase";
  // Short of sag_tilt (0.1 + 0.1 x 0.3 ahead) it is no push.
  EXPECT_GT(pitch_in_a_left_stance(0.25, -0.1).phase_ended, p.sync.min_phase - 0.04);
  // Pitched forward (a push from behind): the landing 0.2 rad further
  // ahead (half the pitch's difference), the swing foot's lift kept.
  const SagCaught ahead = pitch_in_a_left_stance(0.25, 0.2);
  EXPECT_NEAR(on.landing - ahead.landing, 0.2, 0.01);
  EXPECT_GT(ahead.knee_after, p.crouch + 0.1);
}

// The sagittal catch's trigger is the pitch's deviation from the walk's
// own course at that phase of the step, learned online (sag_learn): a walk
// whose trunk pitches 0.1 rad forward and back once a step (2.3 rad/s at
// most; ahead by the absolute trigger's 0.15 s of it, 0.36 rad at its
// extremes: past that trigger's 0.33, which takes a catch in most steps of
// it) takes no catch in 20 s; a push on top of it (0.15 rad and 1.5 rad/s
// back at phase 0.3 of a left stance) is caught within two cycles, from
// the front.
struct CourseRun {
  uint16_t catches_before;  // over the 20 s walk, before the push
  uint16_t catches_after;   // in the 0.1 s from the push on
  int cycles_to_catch;      // from the push (-1: none)
  double landing_change;    // the swing landing 0.05 s after the push, less the one before it (rad, + = back)
};
CourseRun walk_with_a_pitching_trunk(const walk::WalkParameters<double>& p) {
  walk::WalkEngine<double> engine(p);
  engine.set_command({0.3, 0, 0});
  walk::WalkInput<double> in;
  in.imu_valid = true;
  walk::WalkOutput<double> o{};
  const double two_pi = 2 * 3.14159265358979323846, period = p.step_period;
  CourseRun r{0, 0, -1, 0};
  int since = -1;
  double before = 0;
  for (int k = 0; k < 2600; ++k) {
    const walk::WalkState<double>& st = engine.state();
    // The walk's own pitch, a function of the phase (the engine's clock).
    const double phase = st.phase;
    in.trunk_pitch = 0.1 * std::sin(two_pi * phase);
    in.pitch_rate = 0.1 * two_pi / period * std::cos(two_pi * phase);
    if (since < 0 && k > 2000 && st.stance == Side::kLeft && phase > 0.3 && phase < 0.34) {
      since = 0;
      r.catches_before = st.sag_catches;
      before = st.swing_landing;
    }
    if (since >= 0 && since < 10) {  // the push: back 0.15 rad and 1.5 rad/s on top, for 0.1 s
      in.trunk_pitch -= 0.15;
      in.pitch_rate -= 1.5;
    }
    engine.step(in, o);
    if (since >= 0) {
      if (r.cycles_to_catch < 0 && engine.state().sag_catches != r.catches_before) r.cycles_to_catch = since + 1;
      if (since == 4) r.landing_change = engine.state().swing_landing - before;
      if (since == 9) {
        r.catches_after = static_cast<uint16_t>(engine.state().sag_catches - r.catches_before);
        break;
      }
      ++since;
    }
  }
  return r;
}

TEST(WalkEngine, TheSagittalCatchTriggersOnThePitchOffTheWalksOwnCourse) {
  walk::WalkParameters<double> p = open_loop();  // steps of exactly step_period: the phase is the clock
  const CourseRun learned = walk_with_a_pitching_trunk(p);
  EXPECT_EQ(learned.catches_before, 0u) << "the walk's own pitching is no push";
  EXPECT_EQ(learned.catches_after, 1u);
  EXPECT_GE(learned.cycles_to_catch, 1);
  EXPECT_LE(learned.cycles_to_catch, 2) << "caught within two cycles of the push";
  // From the front: the landing behind the one before by the capture
  // point's offset and half the pitch (sag_pitch 0.5) at least.
  EXPECT_GT(learned.landing_change, 0.05);

  walk::WalkParameters<double> absolute = p;  // the trigger before: the pitch 0.15 s ahead itself past 0.33
  absolute.sag_learn = 0;
  absolute.sag_tilt = 0.33;
  absolute.sag_lead = 0.15;
  EXPECT_GT(walk_with_a_pitching_trunk(absolute).catches_before, 20u) << "the absolute trigger takes the walk's own pitch";

  walk::WalkParameters<double> off = p;
  off.sag_tilt = 0;
  const CourseRun none = walk_with_a_pitching_trunk(off);
  EXPECT_EQ(none.catches_before + none.catches_after, 0u) << "sag_tilt 0: off";
}

// The width (on by default) comes and goes through the steps: none while
// the engine crouches and steps in place or below width_from (the
// attacker's dribble); at 0.3 m/s it ramps in at width_rate, the swing
// leg landing out by it; stopping, it is held once the stepping dies out
// (gate_ < 1: both soles down, neither may slide).
TEST(WalkEngine, TheWidthComesThroughTheStepsAndIsHeldStanding) {
  walk::WalkParameters<double> narrow = open_loop(), wide = open_loop();
  narrow.width = 0;
  walk::WalkEngine<double> a(narrow), b(wide);
  auto apart = [](const Sample& w, const Sample& n) { return w.joints[0][1] - n.joints[0][1]; };
  a.set_command({0.1, 0, 0});  // below width_from
  b.set_command({0.1, 0, 0});
  std::vector<Sample> sa = run(a, 4.0), sb = run(b, 4.0);
  for (std::size_t k = 0; k < sa.size(); ++k) ASSERT_NEAR(apart(sb[k], sa[k]), 0.0, 1e-9) << "cycle " << k;
  a.set_command({0.3, 0, 0});
  b.set_command({0.3, 0, 0});
  sa = run(a, 3.0), sb = run(b, 3.0);
  double fastest = 0;  // rad/s of the difference: the stance leg's share of the ramp and the swing leg's landing
  for (std::size_t k = 1; k < sa.size(); ++k)
    fastest = std::max(fastest, std::fabs(apart(sb[k], sa[k]) - apart(sb[k - 1], sa[k - 1])) / kDt);
  EXPECT_NEAR(apart(sb.back(), sa.back()), wide.width, 1e-9) << "the full width at 0.3 m/s";
  EXPECT_LT(fastest, 6 * wide.width_rate) << "in over steps, not at once";
  a.set_command({0, 0, 0});
  b.set_command({0, 0, 0});
  sa = run(a, 4.0), sb = run(b, 4.0);
  ASSERT_DOUBLE_EQ(b.state().gate, 0.0);
  const double held = apart(sb.back(), sa.back());
  EXPECT_GT(held, 0.03) << "standing wide: not all of it taken out";
  for (std::size_t k = sa.size() - 200; k < sa.size(); ++k)  // the last 2 s: stopped at 0.75 s, the gate 0 by 1.75 s
    ASSERT_NEAR(apart(sb[k], sa[k]), held, 1e-9) << "cycle " << k << ": held standing";
}

TEST(WalkEngine, StopsSmoothlyAndStandsInTheCrouch) {
  walk::WalkEngine<double> engine(open_loop());
  engine.set_command({0.3, 0, 0});
  run(engine, 5.0);
  engine.set_command({0, 0, 0});
  std::vector<Sample> s = run(engine, 4.0);
  EXPECT_DOUBLE_EQ(engine.state().vx, 0.0);
  EXPECT_DOUBLE_EQ(engine.state().gate, 0.0);
  // Both legs back at the crouch, level, still; apart by the width held
  // standing (the left out +, the right as far -: the soles level).
  const Sample& last = s.back();
  EXPECT_NEAR(last.joints[0][1], -last.joints[1][1], 1e-6);
  EXPECT_GE(last.joints[0][1], 0.0);
  EXPECT_LE(last.joints[0][1], engine.parameters().width + 1e-9);
  for (int side = 0; side < 2; ++side) {
    EXPECT_NEAR(last.joints[side][1] + last.joints[side][6], 0.0, 1e-3);
    EXPECT_NEAR(last.joints[side][3], engine.parameters().crouch, 1e-3);
    EXPECT_NEAR(last.joints[side][3], s[s.size() - 2].joints[side][3], 1e-6);
  }
}

TEST(WalkControllers, TheThesisRules) {
  EXPECT_DOUBLE_EQ(walk::ankle_torque(2.0, 0.1, 0.04), 2.0 * 0.06);  // eq. 7.28
  // Eq. 7.29 in full: the swing leg lands at minus the stance angle.
  EXPECT_DOUBLE_EQ(walk::symmetric_swing_angle(1.0, -0.15, 0.2, 0.15), -0.2);
  EXPECT_DOUBLE_EQ(walk::symmetric_swing_angle(0.0, -0.15, 0.2, 0.15), -0.15);
  // Eq. 7.30-7.31: half the change at the vertical, none long after it.
  EXPECT_DOUBLE_EQ(walk::sigmoid(0.0), 0.5);
  EXPECT_NEAR(walk::stance_length_change(0.05, 20.0, 0.0, -0.1), 0.05 * 0.1 * 0.5, 1e-12);
  EXPECT_LT(std::fabs(walk::stance_length_change(0.05, 20.0, 0.5, 0.1)), 1e-6);
  EXPECT_NEAR(walk::stance_length_change(0.05, 20.0, -0.5, -0.3), 0.05 * -0.2, 1e-6);
  // 8.3.2: the low-passed peak-to-peak of each cycle, in proportion, clamped.
  walk::FrontalEnergyLimiter<double> f;
  for (int cycle = 0; cycle < 40; ++cycle) {
    for (int k = 0; k < 50; ++k) f.sample(0.05 * std::sin(k * 2 * 3.14159265358979 / 50));
    f.end_cycle(0.3);
  }
  EXPECT_NEAR(f.filtered, 0.1, 1e-3);
  EXPECT_NEAR(f.clearance(2.0, 0.1, 0.5), 0.2, 2e-3);
  EXPECT_DOUBLE_EQ(f.clearance(20.0, 0.1, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(f.clearance(0.1, 0.1, 0.5), 0.1);
}

TEST(WalkControllers, EnergyFeedbackStepLengthOfFig711) {
  // Eqs. 7.11-7.12 (l' = 0, the angle from the vertical, cos to second
  // order): 1/2 (theta'^2 - omega_0^2 theta^2).
  const double omega2 = 9.81 / 0.19;
  EXPECT_DOUBLE_EQ(walk::pendulum_energy(omega2, 0.0, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(walk::pendulum_energy(omega2, 0.1, 0.0), -0.5 * omega2 * 0.01);
  // Swinging through the vertical at the same energy: what the pendulum
  // loses in rate it gains in height (conserved, as 7.4 assumes).
  const double e0 = walk::pendulum_energy(omega2, 0.0, 1.5);
  const double rate_at = std::sqrt(1.5 * 1.5 + omega2 * 0.2 * 0.2);
  EXPECT_NEAR(walk::pendulum_energy(omega2, 0.2, rate_at), e0, 1e-12);
  // The controller: more energy than the reference, a longer step (the
  // landing further forward, negative as eq. 7.29's), in proportion;
  // less, a shorter one; clamped either way.
  walk::EnergyStepControl<double> more, less, same;
  for (int k = 0; k < 200; ++k) {
    more.sample(e0 + 0.5, e0, 0.05);
    less.sample(e0 - 0.5, e0, 0.05);
    same.sample(e0, e0, 0.05);
  }
  EXPECT_NEAR(more.filtered, 0.5, 1e-3);
  EXPECT_NEAR(more.landing_change(0.1, 0.15), -0.05, 1e-4);
  EXPECT_NEAR(less.landing_change(0.1, 0.15), 0.05, 1e-4);
  EXPECT_DOUBLE_EQ(same.landing_change(0.1, 0.15), 0.0);
  EXPECT_DOUBLE_EQ(more.landing_change(1.0, 0.15), -0.15);
  EXPECT_DOUBLE_EQ(less.landing_change(1.0, 0.15), 0.15);
  // The low-pass: one sample moves it by `smoothing` of the error only.
  walk::EnergyStepControl<double> once;
  once.sample(e0 + 1.0, e0, 0.05);
  EXPECT_DOUBLE_EQ(once.filtered, 0.05);
}

TEST(WalkEngine, EnergyStepControlLandsALaggingBodyShorterThanALeadingOne) {
  // The engine with step_control=energy on perfect servos: a stance angle
  // leading the reference (faster, more energy) lands the swing leg further
  // forward than eq. 7.29 off would; one lagging lands it shorter.
  auto landing = [](double theta_offset) {
    walk::WalkParameters<double> p = open_loop();
    p.step_length_control = p.step_energy = true;
    p.stance_from_imu = false;
    walk::WalkEngine<double> engine(p);
    engine.set_command({0.3, 0, 0});
    walk::WalkInput<double> in;
    walk::WalkOutput<double> o{};
    double sum = 0;
    int n = 0;
    for (int k = 0; k < 600; ++k) {
      if (k > 0) {
        in.joints_valid = true;
        for (int side = 0; side < 2; ++side)
          for (int j = 0; j < walk::kLegServos; ++j) in.joints[side][j] = o.joints[side][j];
        // The stance leg's pitch servo (2) and so its angle run ahead by a
        // rate in proportion to the phase: faster than the pattern.
        const int st = engine.state().stance == Side::kLeft ? 0 : 1;
        in.joints[st][2] += theta_offset * engine.state().phase;
        in.joints[st][5] -= theta_offset * engine.state().phase;
      }
      engine.step(in, o);
      if (k * kDt > 4.0) sum += engine.state().swing_landing, ++n;
    }
    return std::make_pair(sum / n, engine.energy_error());
  };
  const auto lead = landing(0.08), lag = landing(-0.08), even = landing(0.0);
  EXPECT_GT(lead.second, even.second + 0.1);
  EXPECT_LT(lag.second, even.second - 0.1);
  EXPECT_LT(lead.first, even.first - 0.01);  // further forward: a longer step
  EXPECT_GT(lag.first, even.first + 0.01);
}

TEST(StanceAngle, PartialKinematicsGivesTheLegsLeanFromTheSole) {
  // PIK leg angles in, the hip's angle over the sole back. For equal upper
  // and lower halves (single knee) and the ankle on the sole the hip-ankle
  // line is the PIK leg angle; the hip yaw turns the sole with the leg and
  // drops out.
  walk::LegGeometry single{0.065, 0.12, 0.0, 0.12, 0.0};
  for (double lean : {-0.2, 0.0, 0.15})
    for (double roll : {-0.1, 0.0, 0.08}) {
      walk::LegPik<double> p{0.4, lean, roll, 0.0, 0.0, 0.1};
      double q[walk::kLegJoints], servos[walk::kLegServos];
      walk::pik_to_joints(p, q);
      walk::leg_servo_angles(q, servos);
      walk::StanceAngles<double> a = walk::stance_angles(Side::kLeft, servos, single);
      EXPECT_NEAR(a.frontal, -roll, 1e-9) << lean << " " << roll;
      // In the leg's rolled plane: tan(theta) = tan(lean) / cos(roll).
      EXPECT_NEAR(a.sagittal, std::atan(std::tan(lean) / std::cos(roll)), 1e-9) << lean << " " << roll;
    }
  // The real leg: the sole 35 mm below the ankle lowers the angles.
  walk::LegPik<double> p{0.4, 0.15, 0.0, 0.0, 0.0, 0.0};
  double q[walk::kLegJoints], servos[walk::kLegServos];
  walk::pik_to_joints(p, q);
  walk::leg_servo_angles(q, servos);
  walk::StanceAngles<double> a = walk::stance_angles(Side::kRight, servos);
  EXPECT_GT(a.sagittal, 0.10);
  EXPECT_LT(a.sagittal, 0.15);
}

TEST(StanceAngle, UprightByTheTrunksTiltAgreesWithALevelSole) {
  // The pelvis pitched (or rolled) by the trunk's tilt and the sole turned
  // back by as much: the sole is level, and both ways give one angle.
  for (double tilt : {-0.15, 0.1, 0.25}) {
    for (int plane = 0; plane < 2; ++plane) {
      walk::LegPik<double> p{0.4, 0.1, plane == 0 ? 0.0 : -0.05, 0.0, 0.0, 0.0};  // a roll would turn the pitch axis
      (plane == 0 ? p.foot_pitch : p.foot_roll) = -tilt;
      double q[walk::kLegJoints], servos[walk::kLegServos];
      walk::pik_to_joints(p, q);
      walk::leg_servo_angles(q, servos);
      walk::StanceAngles<double> sole = walk::stance_angles(Side::kLeft, servos);
      walk::StanceAngles<double> up =
          walk::stance_angles_upright(Side::kLeft, servos, plane == 0 ? tilt : 0.0, plane == 1 ? tilt : 0.0);
      EXPECT_NEAR(up.sagittal, sole.sagittal, 1e-9) << tilt << " " << plane;
      EXPECT_NEAR(up.frontal, sole.frontal, 1e-9) << tilt << " " << plane;
    }
  }
}

TEST(StanceAngle, ThroughPikAgreesWithTheDhChainOverTheWalksRange) {
  // The engine's cheap stance angle (no sine) against the full D-H chain,
  // over random walking poses about the crouch: within 7 mrad.
  const walk::StanceKinematics<double> k = walk::stance_kinematics(0.439);
  const walk::StanceKinematics<float> kf = walk::stance_kinematics(0.439f);
  std::mt19937 rng(3);
  auto u = [&](double range) { return std::uniform_real_distribution<double>(-range, range)(rng); };
  double worst = 0;
  for (int n = 0; n < 2000; ++n) {
    const double s = 0.439 + u(0.05), lp = u(0.3), fp = u(0.15), roll = u(0.1), fr = u(0.1), dk = u(0.01);
    const double hp = lp - s;
    const double servos[walk::kLegServos] = {u(0.1), roll, hp, s + dk, s - dk, fp - hp - 2 * s, fr - roll};
    float servos_f[walk::kLegServos];
    for (int j = 0; j < walk::kLegServos; ++j) servos_f[j] = static_cast<float>(servos[j]);
    const double pitch = u(0.15), troll = u(0.1);
    const Side side = n % 2 ? Side::kLeft : Side::kRight;
    const walk::StanceAngles<double> fk = walk::stance_angles(side, servos);
    const walk::StanceAngles<double> pik = walk::stance_angles_pik(servos, k);
    const walk::StanceAngles<double> fk_up = walk::stance_angles_upright(side, servos, pitch, troll);
    const walk::StanceAngles<double> pik_up = walk::stance_angles_pik_upright(servos, pitch, troll, k);
    const walk::StanceAngles<float> pik_up_f =
        walk::stance_angles_pik_upright(servos_f, static_cast<float>(pitch), static_cast<float>(troll), kf);
    for (double e : {pik.sagittal - fk.sagittal, pik.frontal - fk.frontal, pik_up.sagittal - fk_up.sagittal,
                     pik_up.frontal - fk_up.frontal, pik_up_f.sagittal - fk_up.sagittal, pik_up_f.frontal - fk_up.frontal})
      worst = std::max(worst, std::abs(e));
  }
  EXPECT_LT(worst, 0.007);
  EXPECT_GT(worst, 1e-5) << "an approximation: not the chain itself";
}

TEST(StanceAngle, LinearPredictorExtrapolatesTheBusDelay) {
  walk::LinearPredictor<double> p;
  p.add(1.0, 0.01);
  EXPECT_DOUBLE_EQ(p.predict(0.02), 1.0);  // one sample: held
  p.add(1.1, 0.01);
  EXPECT_NEAR(p.predict(0.02), 1.3, 1e-12);
  EXPECT_NEAR(p.predict(0.0), 1.1, 1e-12);
}

}  // namespace
