// CSBP (cm5_os/csbp, thesis 4.2.3-4.2.4): scenario switches, status
// feedback, failures passed upward (a fall interrupts Kick and the Role
// stands the robot up), the static motions' keyframes, the behaviours on a
// kinematic field, and the strategy's role switching.
//
// The rig: one robot's world model and planner, the walking stand-in, a
// true pose moved by the stand-in's steps, a ball that the robot pushes
// when it walks into it and that a kick sends 2 m on; the camera sees the
// ball within +-35 degrees and 4 m every 100 ms. The pose is given to the
// world model (the localisation has its own tests). Falls are the IMU's
// input, set by each test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "cm5_os/comm/station.hpp"
#include "cm5_os/csbp/planner.hpp"
#include "cm5_os/csbp/walk_standin.hpp"

namespace {

using namespace csbp;

struct Rig {
  world::WorldModel world;
  WalkStandIn walk;
  Planner planner;
  world::Pose2 truth{0, 0, 0};
  world::Point2 ball{10, 10};
  bool ball_on_field = false;
  uint32_t now = 0;
  uint16_t goals[kMotionJoints];
  int goal_writes = 0;
  uint8_t last_motion_ticket_seen = 0;

  explicit Rig(uint8_t id = 3, uint8_t player = 3) {
    world::world_init(world, id, truth);
    standin_init(walk);
    for (uint16_t& g : goals) g = 512;
    WalkInterface w = standin_interface(walk);
    // The stand-in's steps also move the true pose.
    walk_context = w.context;
    walk_take = w.take_step;
    w.context = this;
    w.set_velocity = [](void* c, const WalkVelocity& v) { set_velocity_of(c, v); };
    w.control_cycle = [](void* c, uint16_t dt) { static_cast<Rig*>(c)->inner.control_cycle(static_cast<Rig*>(c)->walk_context, dt); };
    w.is_standing = [](void* c) { return static_cast<Rig*>(c)->inner.is_standing(static_cast<Rig*>(c)->walk_context); };
    w.take_step = [](void* c, world::Odometry& step) { return static_cast<Rig*>(c)->take_step(step); };
    inner = standin_interface(walk);
    const JointSink sink{this, [](void* c, const uint16_t* g) {
                           Rig& r = *static_cast<Rig*>(c);
                           std::memcpy(r.goals, g, sizeof r.goals);
                           ++r.goal_writes;
                         }};
    planner_init(planner, world, w, sink, goals, player);
  }

  static void set_velocity_of(void* c, const WalkVelocity& v) {
    Rig& r = *static_cast<Rig*>(c);
    r.inner.set_velocity(r.walk_context, v);
  }

  bool take_step(world::Odometry& step) {
    if (!walk_take(walk_context, step)) return false;
    const float c = std::cos(truth.theta), s = std::sin(truth.theta);
    truth.x += step.dx * c - step.dy * s;
    truth.y += step.dx * s + step.dy * c;
    truth.theta = world::wrap_angle(truth.theta + step.dtheta);
    push_ball();
    return true;
  }

  void place_ball(float x, float y) {
    ball = world::Point2{x, y};
    ball_on_field = true;
  }

  // The robot's feet push a ball they walk into.
  void push_ball() {
    if (!ball_on_field) return;
    world::Point2 r = world::to_robot_frame(truth, ball);
    if (r.x > -0.05f && r.x < 0.12f && std::fabs(r.y) < 0.10f) {
      r.x = 0.12f;
      ball = world::to_field_frame(truth, r);
    }
  }

  void see() {
    ::world::ekf_reset(world.pose, truth, 0.02f, 0.02f);
    world::Percept p{};
    const world::Point2 r = world::to_robot_frame(truth, ball);
    const float d = std::hypot(r.x, r.y), bearing = std::atan2(r.y, r.x);
    if (ball_on_field && d < 4.0f && std::fabs(bearing) < 0.6f) p.ball = world::BallSighting{true, bearing, d};
    world::world_on_percept(world, p, now);
    world::world_tick(world, now);
  }

  void step() {
    now += kMotionPeriodMs;
    if (now % 100 == 0) see();
    planner_step(planner, now);
    // A kick that ended well sends a ball at the feet 2 m on.
    const Status m = motion_status(planner.motion);
    if ((m.scenario == kMotionKickLeft || m.scenario == kMotionKickRight) && m.outcome == Outcome::kSucceeded &&
        m.ticket != last_motion_ticket_seen) {
      last_motion_ticket_seen = m.ticket;
      const world::Point2 r = world::to_robot_frame(truth, ball);
      if (std::hypot(r.x, r.y) < 0.35f) ball = world::to_field_frame(truth, world::Point2{r.x + 2.0f, r.y});
    }
  }

  template <typename Until>
  bool run_until(uint32_t max_ms, Until until) {
    for (uint32_t end = now + max_ms; now < end;) {
      step();
      if (until()) return true;
    }
    return false;
  }

  float ball_distance() const {
    const world::Point2 r = world::to_robot_frame(truth, ball);
    return std::hypot(r.x, r.y);
  }

  void *walk_context = nullptr;
  bool (*walk_take)(void*, world::Odometry&) = nullptr;
  WalkInterface inner{};
};

TEST(CsbpEngine, ASwitchReplacesTheRunAndARepeatOnlyPassesParameters) {
  Engine e;
  engine_init(e, 0);
  const uint8_t first = engine_request(e, 2);
  EXPECT_TRUE(engine_take_request(e, 100));
  EXPECT_EQ(e.status.ticket, first);
  EXPECT_EQ(e.status.outcome, Outcome::kRunning);
  // The same scenario again while it runs: no new run.
  EXPECT_EQ(engine_request(e, 2), first);
  EXPECT_FALSE(engine_take_request(e, 200));
  EXPECT_EQ(e.started_ms, 100u);
  // Another scenario: a new run and ticket; the old one never shows finished.
  const uint8_t second = engine_request(e, 3);
  EXPECT_NE(second, first);
  EXPECT_TRUE(engine_take_request(e, 300));
  EXPECT_EQ(e.status.scenario, 3);
  EXPECT_FALSE(finished(e.status, first));
  e.status.outcome = Outcome::kSucceeded;
  EXPECT_TRUE(finished(e.status, second));
  // After it finished, the same scenario starts again.
  EXPECT_NE(engine_request(e, 3), second);
  EXPECT_TRUE(engine_take_request(e, 400));
  EXPECT_EQ(e.started_ms, 400u);
}

TEST(CsbpMotion, WalkingThroughTheStandInMovesTheWorldModelsPose) {
  Rig rig;
  MotionParams p;
  p.walk = WalkVelocity{0.1f, 0, 0};
  const uint8_t ticket = switch_motion(rig.planner.motion, kMotionWalk, p);
  for (int i = 0; i < 500; ++i) {  // 5 s
    rig.now += 10;
    switch_motion(rig.planner.motion, kMotionWalk, p);  // each cycle, as a behaviour does
    motion_step(rig.planner.motion, rig.now);
  }
  const Status s = motion_status(rig.planner.motion);
  EXPECT_EQ(s.scenario, kMotionWalk);
  EXPECT_EQ(s.ticket, ticket) << "repeated requests did not restart the walk";
  EXPECT_EQ(s.outcome, Outcome::kRunning);
  // 0.1 m/s after a ramp of two steps, for 5 s.
  EXPECT_GT(rig.world.pose.mean.x, 0.40f);
  EXPECT_LT(rig.world.pose.mean.x, 0.50f);
  EXPECT_NEAR(rig.world.pose.mean.x, rig.truth.x, 1e-4);
  EXPECT_GE(rig.walk.steps, 19);

  // Stand: succeeds once the stand-in has stopped.
  const uint8_t stand = switch_motion(rig.planner.motion, kMotionStand);
  for (int i = 0; i < 200 && !finished(motion_status(rig.planner.motion), stand); ++i) {
    rig.now += 10;
    motion_step(rig.planner.motion, rig.now);
  }
  EXPECT_EQ(motion_status(rig.planner.motion).outcome, Outcome::kSucceeded);
  EXPECT_EQ(rig.walk.current.vx, 0.0f);
}

TEST(CsbpMotion, KeyframesInterpolateAndEndOnTheLastFrame) {
  static const Keyframe frames[] = {
      {100, {600, kKeepJoint}},
      {200, {400, 700}},
  };
  const Clip clip{frames, 2};
  EXPECT_EQ(clip_duration_ms(clip), 300u);
  Player player;
  uint16_t start[kMotionJoints], goals[kMotionJoints];
  for (uint16_t& g : start) g = 500;
  player_start(player, start);
  ASSERT_TRUE(player_step(player, clip, 50, goals));
  EXPECT_EQ(goals[0], 550);  // halfway from 500 to 600
  EXPECT_EQ(goals[1], 500);  // kept
  EXPECT_EQ(player_progress(player, clip), 16);
  ASSERT_TRUE(player_step(player, clip, 150, goals));  // 100 ms into the second frame
  EXPECT_EQ(goals[0], 500);  // halfway from 600 to 400
  EXPECT_EQ(goals[1], 600);  // halfway from 500 to 700
  EXPECT_FALSE(player_step(player, clip, 100, goals));
  EXPECT_EQ(goals[0], 400);
  EXPECT_EQ(goals[1], 700);
  EXPECT_EQ(player_progress(player, clip), 100);
  // Every built-in clip is there, in range and about a second or two long.
  for (uint8_t m : {kMotionKickLeft, kMotionKickRight, kMotionStandUpFront, kMotionStandUpBack, kMotionDiveLeft,
                    kMotionDiveRight, kMotionRollOverLeft, kMotionRollOverRight}) {
    const Clip c = motion_clip(m);
    ASSERT_GT(c.count, 2) << motion_name(m);
    EXPECT_GT(clip_duration_ms(c), 800u) << motion_name(m);
    EXPECT_LT(clip_duration_ms(c), 4000u) << motion_name(m);
    for (uint8_t f = 0; f < c.count; ++f)
      for (uint16_t g : c.frames[f].goal) EXPECT_TRUE(g <= kMaxGoal || g == kKeepJoint);
  }
  EXPECT_EQ(motion_clip(kMotionWalk).count, 0);
}

TEST(CsbpMotion, AKeyframeRecordedFromTheBusGoesOverTheTerminalAndBack) {
  uint16_t present[kMotionJoints];
  for (uint8_t j = 0; j < kMotionJoints; ++j) present[j] = uint16_t(300 + 17 * j);
  present[5] = 0xFFFF;  // that servo did not answer
  Keyframe k;
  keyframe_record(k, 400, present);
  char line[kKeyframeLineBytes];
  const uint8_t n = keyframe_format(k, line);
  EXPECT_EQ(std::string(line, 13), "K 400 300 317");
  EXPECT_LE(n, kKeyframeLineBytes - 1);
  EXPECT_NE(std::string(line).find(" - "), std::string::npos);
  Keyframe back;
  ASSERT_EQ(keyframe_parse(line, back), ParseError::kNone);
  EXPECT_EQ(0, std::memcmp(&back, &k, sizeof k));

  // Bad lines: a clear reason, and the frame untouched.
  const Keyframe before = back;
  EXPECT_EQ(keyframe_parse("X 400 1 2", back), ParseError::kNotAKeyframe);
  EXPECT_EQ(keyframe_parse("K 400 512 512", back), ParseError::kTooFewJoints);
  EXPECT_EQ(keyframe_parse("K 0 512", back), ParseError::kOutOfRange);
  std::string over = "K 100";
  for (int j = 0; j < kMotionJoints; ++j) over += j == 3 ? " 1024" : " 512";
  EXPECT_EQ(keyframe_parse(over.c_str(), back), ParseError::kOutOfRange);
  std::string letters = "K 100";
  for (int j = 0; j < kMotionJoints; ++j) letters += j == 3 ? " 5x2" : " 512";
  EXPECT_EQ(keyframe_parse(letters.c_str(), back), ParseError::kBadNumber);
  std::string extra = "K 100";
  for (int j = 0; j <= kMotionJoints; ++j) extra += " 512";
  EXPECT_EQ(keyframe_parse(extra.c_str(), back), ParseError::kTooManyJoints);
  EXPECT_EQ(0, std::memcmp(&back, &before, sizeof back));
  EXPECT_STREQ(parse_error_name(ParseError::kTooFewJoints), "too few joints");
}

TEST(CsbpMotion, AKickPlaysItsKeyframesAndReportsProgress) {
  Rig rig;
  const uint8_t ticket = switch_motion(rig.planner.motion, kMotionKickRight);
  uint8_t last_progress = 0;
  bool progress_rose = true;
  while (!finished(motion_status(rig.planner.motion), ticket) && rig.now < 5000) {
    rig.now += 10;
    motion_step(rig.planner.motion, rig.now);
    const uint8_t p = motion_status(rig.planner.motion).progress;
    progress_rose = progress_rose && p >= last_progress;
    last_progress = p;
  }
  const Status s = motion_status(rig.planner.motion);
  EXPECT_EQ(s.outcome, Outcome::kSucceeded);
  EXPECT_EQ(s.progress, 100);
  EXPECT_TRUE(progress_rose);
  EXPECT_NEAR(rig.now, clip_duration_ms(motion_clip(kMotionKickRight)), 30);
  const Clip clip = motion_clip(kMotionKickRight);
  EXPECT_EQ(0, std::memcmp(rig.goals, clip.frames[clip.count - 1].goal, 20 * sizeof(uint16_t)))
      << "the last frame's goals were written (the head's two kept)";
  EXPECT_GT(rig.goal_writes, 100);
}

TEST(CsbpBehaviour, SearchBallTurnsUntilTheBallIsSeenOrGivesUp) {
  Rig rig;
  rig.place_ball(-1.0f, 0.3f);  // behind the robot
  const uint8_t ticket = switch_behaviour(rig.planner.behaviour, kBehaviourSearchBall);
  ASSERT_TRUE(rig.run_until(20000, [&] { return finished(behaviour_status(rig.planner.behaviour), ticket); }));
  EXPECT_EQ(behaviour_status(rig.planner.behaviour).outcome, Outcome::kSucceeded);
  EXPECT_TRUE(rig.world.ball.known);
  EXPECT_GT(std::fabs(rig.truth.theta), 2.0f) << "it turned round";

  Rig empty;
  const uint8_t t2 = switch_behaviour(empty.planner.behaviour, kBehaviourSearchBall);
  uint8_t progress_seen = 0;
  ASSERT_TRUE(empty.run_until(30000, [&] {
    progress_seen = std::max(progress_seen, behaviour_status(empty.planner.behaviour).progress);
    return finished(behaviour_status(empty.planner.behaviour), t2);
  }));
  const Status s = behaviour_status(empty.planner.behaviour);
  EXPECT_EQ(s.outcome, Outcome::kFailed);
  EXPECT_EQ(s.reason, Reason::kBallNotFound);
  EXPECT_GT(progress_seen, 90);
  EXPECT_GE(empty.now, default_behaviour_tuning().search_timeout_ms);
}

TEST(CsbpBehaviour, GoToBallReachesTheBallWithTheGoalBehindIt) {
  Rig rig;
  rig.truth = world::Pose2{-1.0f, 0.5f, 0.0f};
  rig.place_ball(0.2f, -0.2f);
  rig.see();
  const uint8_t ticket = switch_behaviour(rig.planner.behaviour, kBehaviourGoToBall);
  uint8_t progress_max = 0;
  ASSERT_TRUE(rig.run_until(30000, [&] {
    progress_max = std::max(progress_max, behaviour_status(rig.planner.behaviour).progress);
    return finished(behaviour_status(rig.planner.behaviour), ticket);
  }));
  EXPECT_EQ(behaviour_status(rig.planner.behaviour).outcome, Outcome::kSucceeded);
  EXPECT_LT(rig.ball_distance(), 0.25f);
  EXPECT_GT(progress_max, 50);
  EXPECT_TRUE(rig.planner.behaviour.has_ball);
  // Facing roughly the yellow goal (+x): the goal behind the ball.
  EXPECT_LT(std::fabs(rig.truth.theta), 0.7f);

  // The ball taken away: GoToBall fails with kBallLost.
  rig.ball_on_field = false;
  rig.place_ball(-1.5f, 1.5f);
  rig.ball_on_field = false;
  rig.world.ball.known = false;
  const uint8_t t2 = switch_behaviour(rig.planner.behaviour, kBehaviourGoToBall);
  ASSERT_TRUE(rig.run_until(5000, [&] { return finished(behaviour_status(rig.planner.behaviour), t2); }));
  EXPECT_EQ(behaviour_status(rig.planner.behaviour).reason, Reason::kBallLost);
}

// The feet apart (the walk reports each foot's centre 0.11 m off the
// robot's centre line: the walking engine's width at the kick's speed,
// docs/walking.md): GoToBall for a kick lines the ball up on the foot on
// the robot's side of the line from the goal through the ball, its centre
// over that foot's inner edge (0.11 - 0.05 m off the middle; the sole is
// 10 cm wide), not between the feet, where it would go through the 12 cm
// gap; for the dribble, between them. The walking kick then keeps it there
// as it walks the ball towards the goal (docs/playing.md, "The kick").
TEST(CsbpBehaviour, ForAKickTheBallIsLinedUpOnAFootNotBetweenTheFeet) {
  for (const bool kick : {true, false}) {
    SCOPED_TRACE(kick ? "for a kick" : "for the dribble");
    Rig rig;
    rig.planner.motion.walk.foot_offset = [](void*) { return 0.11f; };
    rig.planner.behaviour.tuning.kick_walk_ms = 2500;
    // Left of the line from the yellow goal's centre (3, 0) through the
    // ball: the ball goes on the right foot.
    rig.truth = world::Pose2{1.0f, 0.3f, 0.0f};
    rig.place_ball(1.6f, 0.1f);
    rig.see();
    BehaviourParams p{};
    p.kick = kick;
    const uint8_t ticket = switch_behaviour(rig.planner.behaviour, kBehaviourGoToBall, p);
    ASSERT_TRUE(rig.run_until(30000, [&] { return finished(behaviour_status(rig.planner.behaviour), ticket); }));
    ASSERT_EQ(behaviour_status(rig.planner.behaviour).outcome, Outcome::kSucceeded);
    EXPECT_TRUE(rig.planner.behaviour.has_ball);
    const world::Point2 at = world::to_robot_frame(rig.truth, rig.ball);
    EXPECT_LT(at.x, 0.25f);
    if (kick) {
      EXPECT_NEAR(at.y, -0.06f, 0.03f) << "in front of the right foot's inner edge";
      EXPECT_LT(at.y, -0.03f) << "not between the feet";
    } else {
      EXPECT_NEAR(at.y, 0.0f, 0.03f) << "between the feet";
    }
    if (!kick) continue;
    // The walking kick: the ball stays on the right foot's line while the
    // robot walks it on (the rig's feet push a ball they walk into).
    const uint8_t k = switch_behaviour(rig.planner.behaviour, kBehaviourKick);
    float sum = 0, lo = 1, hi = -1;
    int n = 0;
    ASSERT_TRUE(rig.run_until(5000, [&] {
      const world::Point2 r = world::to_robot_frame(rig.truth, rig.ball);
      if (r.x < 0.3f) {
        sum += r.y, ++n;
        lo = std::min(lo, r.y), hi = std::max(hi, r.y);
      }
      return finished(behaviour_status(rig.planner.behaviour), k);
    }));
    EXPECT_EQ(behaviour_status(rig.planner.behaviour).outcome, Outcome::kSucceeded);
    ASSERT_GT(n, 100) << "the ball at the feet through the kick";
    EXPECT_NEAR(sum / n, -0.06f, 0.02f);
    EXPECT_LT(hi, -0.03f) << "never between the feet";
    EXPECT_GT(lo, -0.11f) << "never beyond the foot's centre";
    EXPECT_GT(rig.ball.x, 2.0f) << "walked on towards the goal";
  }
}

// The test: a fall interrupts Kick, the failure passes up, and the
// Role stands the robot up before it plays on.
TEST(CsbpRole, AFallInterruptsKickAndTheRoleStandsTheRobotUp) {
  Rig rig;
  rig.world.game.phase = world::GamePhase::kPlaying;
  rig.truth = world::Pose2{1.6f, 0.0f, 0.0f};
  rig.place_ball(1.75f, -0.03f);  // at the feet, 1.25 m from the goal: the attacker kicks
  rig.see();
  switch_role(rig.planner.role, kRoleAttacker);
  // Run until the kick motion is a third through, then fall on the belly.
  ASSERT_TRUE(rig.run_until(10000, [&] {
    const Status m = motion_status(rig.planner.motion);
    return m.scenario == kMotionKickRight && m.progress > 30;
  }));
  EXPECT_EQ(behaviour_status(rig.planner.behaviour).scenario, kBehaviourKick);
  const uint8_t kick_ticket = behaviour_status(rig.planner.behaviour).ticket;
  world::world_on_attitude(rig.world, 1.4f, 0.0f);
  rig.step();
  // The motion failed for the fall, and the Kick behaviour with the same reason.
  EXPECT_EQ(motion_status(rig.planner.motion).outcome, Outcome::kFailed);
  EXPECT_EQ(motion_status(rig.planner.motion).reason, Reason::kFell);
  ASSERT_TRUE(rig.run_until(100, [&] { return finished(behaviour_status(rig.planner.behaviour), kick_ticket); }));
  EXPECT_EQ(behaviour_status(rig.planner.behaviour).outcome, Outcome::kFailed);
  EXPECT_EQ(behaviour_status(rig.planner.behaviour).reason, Reason::kFell);
  // The role stands the robot up: StandUp, then the front stand-up motion.
  ASSERT_TRUE(rig.run_until(200, [&] { return motion_status(rig.planner.motion).scenario == kMotionStandUpFront; }));
  EXPECT_TRUE(rig.planner.role.recovering);
  EXPECT_EQ(rig.planner.role.falls, 1);
  EXPECT_EQ(behaviour_status(rig.planner.behaviour).scenario, kBehaviourStandUp);
  EXPECT_EQ(role_status(rig.planner.role).scenario, kRoleAttacker);
  EXPECT_EQ(role_status(rig.planner.role).outcome, Outcome::kRunning);
  // The body comes up as the motion plays (the IMU says so at 80 %).
  ASSERT_TRUE(rig.run_until(5000, [&] { return motion_status(rig.planner.motion).progress > 80; }));
  world::world_on_attitude(rig.world, 0.1f, 0.0f);
  ASSERT_TRUE(rig.run_until(3000, [&] { return !rig.planner.role.recovering; }));
  EXPECT_EQ(motion_status(rig.planner.motion).outcome, Outcome::kSucceeded);
  EXPECT_EQ(behaviour_status(rig.planner.behaviour).outcome, Outcome::kSucceeded);
  // And plays on: the attacker goes back to the ball and kicks it into the goal.
  ASSERT_TRUE(rig.run_until(30000, [&] { return rig.ball.x > 3.0f; }));
  EXPECT_EQ(rig.planner.role.falls, 1);
  EXPECT_LT(std::fabs(rig.ball.y), 0.75f) << "between the posts";
}

// Without a fall: from the centre circle the attacker searches, goes to the
// ball, dribbles and kicks it into the yellow goal.
TEST(CsbpRole, TheAttackerScoresFromTheCentre) {
  Rig rig;
  rig.world.game.phase = world::GamePhase::kPlaying;
  rig.truth = world::Pose2{-0.5f, 0.6f, 2.0f};  // facing away
  rig.place_ball(0.3f, -0.2f);
  switch_role(rig.planner.role, kRoleAttacker);
  bool searched = false, dribbled = false, kicked = false;
  ASSERT_TRUE(rig.run_until(120000, [&] {
    const uint8_t b = behaviour_status(rig.planner.behaviour).scenario;
    searched |= b == kBehaviourSearchBall;
    dribbled |= b == kBehaviourDribble;
    kicked |= b == kBehaviourKick;
    return rig.ball.x > 3.0f;
  })) << "ball at " << rig.ball.x << "," << rig.ball.y;
  EXPECT_TRUE(searched);
  EXPECT_TRUE(dribbled);
  EXPECT_TRUE(kicked);
  EXPECT_LT(std::fabs(rig.ball.y), 0.75f);
}

TEST(CsbpRole, TheKeeperDivesAtAFastBallAndGetsUpAgain) {
  Rig rig(1, 1);
  rig.world.game.phase = world::GamePhase::kPlaying;
  rig.truth = world::Pose2{-2.75f, 0.0f, 0.0f};  // on its line, team 0 defends the blue goal (-x)
  rig.place_ball(0.0f, 0.3f);
  switch_role(rig.planner.role, kRoleGoalKeeper);
  ASSERT_TRUE(rig.run_until(20000, [&] { return behaviour_status(rig.planner.behaviour).scenario == kBehaviourBlockOpponent; }));
  rig.run_until(2000, [] { return false; });
  // A shot: 1.5 m/s at the goal.
  bool dived = false;
  ASSERT_TRUE(rig.run_until(5000, [&] {
    rig.ball.x -= 0.015f;
    if (rig.ball.x < -2.6f) rig.ball.x = -2.6f;
    const uint8_t m = motion_status(rig.planner.motion).scenario;
    dived = m == kMotionDiveLeft || m == kMotionDiveRight;
    return dived;
  }));
  EXPECT_EQ(motion_status(rig.planner.motion).scenario, kMotionDiveLeft) << "the ball comes on its left (+y)";
  // It lands on its side (the right one: roll +); the role stands it up:
  // the roll onto the back with the right arm, then the back stand-up.
  ASSERT_TRUE(rig.run_until(3000, [&] { return motion_status(rig.planner.motion).outcome == Outcome::kSucceeded; }));
  world::world_on_attitude(rig.world, 0.0f, 1.4f);
  ASSERT_TRUE(rig.run_until(1000, [&] { return rig.planner.role.recovering; }));
  // The stand-up's first motion within the fall's grace (the block
  // behaviour may still run when the posture turns).
  ASSERT_TRUE(rig.run_until(600, [&] { return motion_status(rig.planner.motion).scenario == kMotionRollOverRight; }));
  ASSERT_TRUE(rig.run_until(4000, [&] { return motion_status(rig.planner.motion).scenario != kMotionRollOverRight; }));
  EXPECT_EQ(motion_status(rig.planner.motion).scenario, kMotionStandUpBack);
}

TEST(CsbpStrategy, TheArrangementAndTheNearestFieldPlayerAttacks) {
  world::WorldModel w;
  world::world_init(w, 2, world::Pose2{0, 0, 0});
  w.game.strategy = kStrategyBalanced;
  EXPECT_EQ(arranged_role(kStrategyBalanced, 1), kRoleGoalKeeper);
  EXPECT_EQ(arranged_role(kStrategyBalanced, 2), kRoleDefender);
  EXPECT_EQ(arranged_role(kStrategyBalanced, 3), kRoleAttacker);
  EXPECT_EQ(arranged_role(kStrategyOffensive, 2), kRoleAttacker);
  EXPECT_EQ(arranged_role(kStrategyDefensive, 3), kRoleDefender);

  // Robot 2 sees the ball 1 m away; mate 3 (the attacker) 1.2 m away.
  w.ball.known = true;
  w.ball.relative = world::Point2{1.0f, 0};
  world::TeamMate mate{};
  mate.id = 3;
  mate.role = kRoleAttacker;
  mate.ball_seen = true;
  mate.pose = world::Pose2{0, 1.0f, 0};
  mate.ball = world::Point2{1.2f, 1.0f};
  world::world_on_team_mate(w, mate, 0);
  EXPECT_EQ(choose_role(w, 2, kRoleDefender), kRoleDefender) << "within the margin the attacker keeps its role";
  w.mates[0].ball = world::Point2{1.5f, 1.0f};  // 1.5 m: we are 0.5 nearer
  EXPECT_EQ(choose_role(w, 2, kRoleDefender), kRoleAttacker);
  // Now we attack and the mate is defender; it must be nearer by the margin to take over.
  w.mates[0].role = kRoleDefender;
  w.mates[0].ball = world::Point2{0.85f, 1.0f};
  EXPECT_EQ(choose_role(w, 2, kRoleAttacker), kRoleAttacker);
  w.mates[0].ball = world::Point2{0.5f, 1.0f};
  EXPECT_EQ(choose_role(w, 2, kRoleAttacker), kRoleDefender);
  // A fallen mate does not count; the keeper is always the keeper.
  w.mates[0].fallen = true;
  EXPECT_EQ(choose_role(w, 2, kRoleAttacker), kRoleAttacker);
  EXPECT_EQ(choose_role(w, 1, kRoleAttacker), kRoleGoalKeeper);
}

// Two robots' planners, their status packets through the comm station (in
// memory), the server's start: exactly one attacks, the other defends, and
// they swap when the ball goes over to the defender.
TEST(CsbpStrategy, TwoTeamMatesAvoidTheConflictThroughTheirStatusPackets) {
  Rig a(2, 2), b(3, 3);
  a.truth = world::Pose2{-1.0f, 0.0f, 0.0f};
  b.truth = world::Pose2{0.5f, 0.0f, 0.0f};
  a.place_ball(1.0f, 0.0f);
  b.place_ball(1.0f, 0.0f);
  const comm::FieldLimits limits{kRoleCount, kBehaviourCount, kMotionCount, kStrategyCount};
  comm::Station sa, sb;
  comm::station_init(sa, 2, 500, limits);
  comm::station_init(sb, 3, 500, limits);
  uint8_t packet[comm::kMaxPacketBytes];
  const uint8_t n = comm::encode_server({comm::PacketType::kServer, comm::kServerId, 0},
                                        {comm::ServerCommand::kGameStart, comm::kBroadcastTarget, 0, 0, false}, packet);
  ASSERT_EQ(comm::station_apply(sa, a.world, packet, n, 0), comm::Reject::kNone);
  ASSERT_EQ(comm::station_apply(sb, b.world, packet, n, 0), comm::Reject::kNone);
  auto exchange = [&](Rig& from, comm::Station& s_from, Rig& to, comm::Station& s_to) {
    const comm::Decision d{role_status(from.planner.role).scenario, behaviour_status(from.planner.behaviour).scenario,
                           motion_status(from.planner.motion).scenario};
    const uint8_t len = comm::station_status_due(s_from, from.world, d, from.now, packet);
    if (len) {
      EXPECT_EQ(comm::station_apply(s_to, to.world, packet, len, to.now), comm::Reject::kNone);
    }
  };
  int both_attacking_steps = 0;
  for (int i = 0; i < 1000; ++i) {  // 10 s
    a.step();
    b.step();
    exchange(a, sa, b, sb);
    exchange(b, sb, a, sa);
    both_attacking_steps += role_status(a.planner.role).scenario == kRoleAttacker &&
                            role_status(b.planner.role).scenario == kRoleAttacker;
  }
  EXPECT_EQ(role_status(b.planner.role).scenario, kRoleAttacker) << "robot 3 is nearer the ball";
  EXPECT_EQ(role_status(a.planner.role).scenario, kRoleDefender);
  EXPECT_LT(both_attacking_steps, 100) << "a conflict lasts at most a status period or two";
  EXPECT_GE(sa.accepted, 15);

  // The ball is moved behind robot 2 (the defender), far from robot 3.
  a.place_ball(-1.8f, 0.0f);
  b.place_ball(-1.8f, 0.0f);
  for (int i = 0; i < 1500; ++i) {
    a.step();
    b.step();
    exchange(a, sa, b, sb);
    exchange(b, sb, a, sa);
  }
  EXPECT_EQ(role_status(a.planner.role).scenario, kRoleAttacker);
  EXPECT_EQ(role_status(b.planner.role).scenario, kRoleDefender);
}

}  // namespace
