#include "behaviour_layer.hpp"

#include <math.h>

#include "mcu/hal/system.hpp"

namespace csbp {

BehaviourTuning default_behaviour_tuning() {
  BehaviourTuning t;
  t.walk_speed = 0.20f;
  t.turn_speed = 0.8f;
  t.search_turn = 0.6f;
  t.search_timeout_ms = 25000;  // more than two turns at 0.6 rad/s
  t.at_ball_distance = 0.22f;
  t.at_ball_bearing = 0.35f;
  t.dribble_lost_distance = 0.5f;
  t.dribble_done_distance = 1.0f;
  t.position_tolerance = 0.15f;
  t.position_timeout_ms = 30000;
  t.dive_distance = 1.2f;
  t.dive_speed = 0.4f;
  t.kick_walk_ms = 0;
  t.kick_speed = 0.3f;
  return t;
}

namespace {

// The keeper's ball speed (block_opponent): windows of 250 ms, three in a
// row, on the distance smoothed by 5 % a step (0.2 s): a jump of the
// estimate (a frame far off, then dead reckoning) is over in two windows.
constexpr uint32_t kBlockSpeedWindowMs = 250;
constexpr uint8_t kBlockComingWindows = 3;
constexpr float kBlockSmoothing = 0.05f;

// A ball lined up on a foot: its centre over the foot's inner edge (the
// 2009 sole is 10 cm wide), half the ball in front of the toes. Squarely in
// front of the foot's centre the swinging sole, 5 cm up at mid-swing, rides
// up onto the ball and the robot falls; between the feet apart (a 9-12 cm
// gap) the ball goes through (docs/playing.md, "The kick"). At the hips'
// width alone (the narrow walk, the keyframe kick) that is 1.5 cm off the
// middle, as the ball was before.
constexpr float kKickInset = 0.05f;

float clamp(float v, float limit) { return v > limit ? limit : v < -limit ? -limit : v; }
float distance_of(const world::Point2& p) { return sqrtf(p.x * p.x + p.y * p.y); }
float bearing_of(const world::Point2& p) { return atan2f(p.y, p.x); }

const world::BallState& ball(const BehaviourLayer& b) { return b.world->ball; }
bool fallen(const BehaviourLayer& b) { return b.world->posture != world::Posture::kUpright; }

void walk_at(BehaviourLayer& b, float vx, float vy, float vyaw) {
  MotionParams p;
  p.walk = WalkVelocity{vx, vy, vyaw};
  b.motion_ticket = switch_motion(*b.motion, kMotionWalk, p);
}

void stop(BehaviourLayer& b) { b.motion_ticket = switch_motion(*b.motion, kMotionStand); }

bool motion_done(const BehaviourLayer& b) { return finished(motion_status(*b.motion), b.motion_ticket); }
Status motion(const BehaviourLayer& b) { return motion_status(*b.motion); }

// The ball in front of a point `line` m left of the robot's centre (a
// foot's centre; 0: between the feet), near enough and straight enough
// ahead of it to kick or dribble.
bool at_ball(const BehaviourLayer& b, float line) {
  const world::Point2 r{ball(b).relative.x, ball(b).relative.y - line};
  return distance_of(r) < b.tuning.at_ball_distance && fabsf(bearing_of(r)) < b.tuning.at_ball_bearing;
}

// Where a ball lined up on a foot lies across the robot (m, + left): foot
// +1 the left, -1 the right, 0 between the feet. The foot's centre as the
// walk puts it now (the feet apart at speed: cm5_os/walk's `width`, through
// the Motion layer), less kKickInset towards the middle.
float foot_line(const BehaviourLayer& b, int8_t foot) { return foot * (motion_foot_offset(*b.motion) - kKickInset); }

// Walks towards a point of the robot's frame, turning to face `facing`
// (a bearing) on the way in.
void walk_towards(BehaviourLayer& b, const world::Point2& p, float facing, float speed) {
  const float d = distance_of(p), heading = bearing_of(p);
  const float vx = d * cosf(heading) > 0 ? speed * (d < 0.5f ? d / 0.5f : 1.0f) * cosf(heading) : 0.0f;
  const float vy = clamp(0.5f * p.y, 0.5f * speed);
  const float turn = d > 0.4f ? heading : facing;
  walk_at(b, vx, vy, clamp(1.5f * turn, b.tuning.turn_speed));
}

// A fall below passes up as it is.
#define BEHAVIOUR_FAIL_ON_FALL(b)                                                  \
  do {                                                                             \
    if (fallen(b)) SCENARIO_FAIL((b).engine, Reason::kFell);                       \
  } while (0)

Outcome stand(BehaviourLayer& b) {
  SCENARIO_BEGIN(b.engine);
  stop(b);
  SCENARIO_AWAIT(b.engine, motion_done(b));
  if (motion(b).outcome == Outcome::kFailed) SCENARIO_FAIL(b.engine, motion(b).reason);
  SCENARIO_END(b.engine);
}

// Turns on the spot until the ball is seen; fails after the timeout.
Outcome search_ball(BehaviourLayer& b) {
  SCENARIO_BEGIN(b.engine);
  while (!ball(b).known) {
    BEHAVIOUR_FAIL_ON_FALL(b);
    if (engine_elapsed_ms(b.engine) > b.tuning.search_timeout_ms) SCENARIO_FAIL(b.engine, Reason::kBallNotFound);
    b.engine.status.progress = static_cast<uint8_t>(engine_elapsed_ms(b.engine) * 100 / b.tuning.search_timeout_ms);
    walk_at(b, 0, 0, b.tuning.search_turn);
    SCENARIO_YIELD(b.engine);
  }
  stop(b);
  SCENARIO_END(b.engine);
}

// Walks to the ball, coming round it so that the opponent goal is behind
// it, until the ball is at the feet: between them (to dribble), or, when
// the Kick follows (params.kick), in front of one foot, the one on the
// robot's side of the line from the goal through the ball. With the feet
// apart (the kick's speed) a ball between them goes through the gap
// (docs/playing.md, "The kick").
Outcome go_to_ball(BehaviourLayer& b) {
  SCENARIO_BEGIN(b.engine);
  if (!ball(b).known) SCENARIO_FAIL(b.engine, Reason::kBallLost);
  b.locals.approach.start_distance = distance_of(ball(b).relative);
  b.locals.approach.foot = 0;
  if (b.params.kick) {
    const world::Point2 goal = world::to_robot_frame(b.world->pose.mean, world::opponent_goal(*b.world));
    const world::Point2& r = ball(b).relative;
    // The robot left of the line (looking along it to the goal): the ball
    // goes on its right foot.
    b.locals.approach.foot = (goal.y - r.y) * r.x - (goal.x - r.x) * r.y > 0 ? -1 : 1;
  }
  while (!at_ball(b, foot_line(b, b.locals.approach.foot))) {
    BEHAVIOUR_FAIL_ON_FALL(b);
    if (!ball(b).known) SCENARIO_FAIL(b.engine, Reason::kBallLost);
    {
      const world::Point2 goal = world::to_robot_frame(b.world->pose.mean, world::opponent_goal(*b.world));
      const float d = distance_of(ball(b).relative);
      const float progress = 100.0f * (1.0f - d / (b.locals.approach.start_distance + 0.01f));
      b.engine.status.progress = static_cast<uint8_t>(progress < 0 ? 0 : progress > 99 ? 99 : progress);
      // Aim a little behind the ball on the line from the goal through it,
      // also when near but coming from the side (more than 25 degrees off
      // that line): walking straight in would push the ball sideways
      // (found on the ODE robot, whose feet roll the ball away). For a
      // kick the robot's centre goes beside that line by the foot's offset.
      const world::Point2& r = ball(b).relative;
      const float gx = goal.x - r.x, gy = goal.y - r.y, g = sqrtf(gx * gx + gy * gy) + 1e-3f;
      const float line = foot_line(b, b.locals.approach.foot);
      world::Point2 aim{r.x + line * gy / g, r.y - line * gx / g};
      const float aligned = (aim.x * gx + aim.y * gy) / (g * (distance_of(aim) + 1e-3f));
      if (d > 0.4f || aligned < 0.9f) {
        aim.x -= 0.2f * gx / g;
        aim.y -= 0.2f * gy / g;
      }
      walk_towards(b, aim, bearing_of(world::Point2{r.x, r.y - line}), b.tuning.walk_speed);
    }
    SCENARIO_YIELD(b.engine);
  }
  stop(b);
  SCENARIO_END(b.engine);
}

// Walks the ball towards the opponent goal, keeping it in front.
Outcome dribble(BehaviourLayer& b) {
  SCENARIO_BEGIN(b.engine);
  for (;;) {
    BEHAVIOUR_FAIL_ON_FALL(b);
    if (!ball(b).known || distance_of(ball(b).relative) > b.tuning.dribble_lost_distance)
      SCENARIO_FAIL(b.engine, Reason::kBallLost);
    {
      const world::Point2 goal = world::opponent_goal(*b.world);
      const float dx = goal.x - ball(b).field.x, dy = goal.y - ball(b).field.y;
      const float to_goal = sqrtf(dx * dx + dy * dy);
      if (to_goal < b.tuning.dribble_done_distance) break;
      b.engine.status.progress = static_cast<uint8_t>(to_goal > 6.0f ? 0 : 100.0f * (6.0f - to_goal) / 6.0f);
      const float goal_bearing = bearing_of(world::to_robot_frame(b.world->pose.mean, goal));
      walk_at(b, 0.6f * b.tuning.walk_speed, clamp(0.8f * ball(b).relative.y, 0.05f),
              clamp(goal_bearing, 0.5f * b.tuning.turn_speed));
    }
    SCENARIO_YIELD(b.engine);
  }
  stop(b);
  SCENARIO_END(b.engine);
}

// Kicks with the foot on the ball's side; the motion's failure (a fall)
// passes up with its reason. The walking kick keeps the ball on that
// foot's line (foot_line: the feet come apart as it speeds up, and a ball
// between them would go through) and heads for the goal's centre along it.
Outcome kick(BehaviourLayer& b) {
  SCENARIO_BEGIN(b.engine);
  if (!ball(b).known || distance_of(ball(b).relative) > 1.5f * b.tuning.at_ball_distance)
    SCENARIO_FAIL(b.engine, Reason::kBallLost);
  b.locals.kick.foot = ball(b).relative.y > 0 ? 1 : -1;
  // The walking kick: through the ball at speed, aimed at the goal's centre.
  while (b.tuning.kick_walk_ms > 0 && engine_elapsed_ms(b.engine) < b.tuning.kick_walk_ms) {
    BEHAVIOUR_FAIL_ON_FALL(b);
    b.engine.status.progress = static_cast<uint8_t>(engine_elapsed_ms(b.engine) * 100 / b.tuning.kick_walk_ms);
    {
      const float line = foot_line(b, b.locals.kick.foot);
      const world::Point2 goal = world::to_robot_frame(b.world->pose.mean, world::opponent_goal(*b.world));
      const float off = ball(b).known ? ball(b).relative.y - line : 0.0f;
      walk_at(b, b.tuning.kick_speed, clamp(0.8f * off, 0.08f),
              clamp(bearing_of(world::Point2{goal.x, goal.y - line}), 0.3f));
    }
    SCENARIO_YIELD(b.engine);
  }
  if (b.tuning.kick_walk_ms > 0) {
    stop(b);
    SCENARIO_SUCCEED(b.engine);
  }
  b.motion_ticket = switch_motion(*b.motion, b.locals.kick.foot > 0 ? kMotionKickLeft : kMotionKickRight);
  while (!motion_done(b)) {
    b.engine.status.progress = motion(b).ticket == b.motion_ticket ? motion(b).progress : 0;
    SCENARIO_YIELD(b.engine);
  }
  if (motion(b).outcome == Outcome::kFailed) SCENARIO_FAIL(b.engine, motion(b).reason);
  SCENARIO_END(b.engine);
}

// The keeper: on the goal line between the ball and the goal's centre,
// facing the ball; a ball coming close and fast makes it dive to its side.
Outcome block_opponent(BehaviourLayer& b) {
  SCENARIO_BEGIN(b.engine);
  b.locals.block.last_distance = -1;
  b.locals.block.coming = 0;
  for (;;) {
    BEHAVIOUR_FAIL_ON_FALL(b);
    if (ball(b).known) {
      const float d = distance_of(ball(b).relative);
      // The ball's approach: its distance smoothed, over windows of
      // kBlockSpeedWindowMs, fast in kBlockComingWindows in a row. On the
      // raw distance between two steps (10 ms) a frame's noise (+-25 % at
      // 1.5 m on the walking robot) read as metres a second, and the keeper
      // dived at a ball lying still (robot_sim --match keeper).
      auto& k = b.locals.block;
      k.distance = k.last_distance < 0 ? d : k.distance + kBlockSmoothing * (d - k.distance);
      const uint32_t dt = b.engine.now_ms - k.last_ms;
      if (k.last_distance < 0 || dt >= kBlockSpeedWindowMs) {
        const bool fast = k.last_distance > 0 && (k.last_distance - k.distance) * 1000.0f / dt > b.tuning.dive_speed;
        k.coming = fast ? static_cast<uint8_t>(k.coming + 1) : 0;
        k.last_distance = k.distance;
        k.last_ms = b.engine.now_ms;
      }
      if (k.coming >= kBlockComingWindows && k.distance < b.tuning.dive_distance) break;
      const world::Point2 goal = world::own_goal(*b.world);
      const float side = goal.x > 0 ? -1.0f : 1.0f;  // into the field
      const world::Point2 spot{goal.x + side * 0.25f, clamp(0.5f * ball(b).field.y, 0.6f)};
      walk_towards(b, world::to_robot_frame(b.world->pose.mean, spot), bearing_of(ball(b).relative),
                   0.5f * b.tuning.walk_speed);
    } else {
      stop(b);
    }
    SCENARIO_YIELD(b.engine);
  }
  b.motion_ticket = switch_motion(*b.motion, ball(b).relative.y > 0 ? kMotionDiveLeft : kMotionDiveRight);
  SCENARIO_AWAIT(b.engine, motion_done(b));
  if (motion(b).outcome == Outcome::kFailed) SCENARIO_FAIL(b.engine, motion(b).reason);
  SCENARIO_END(b.engine);
}

Outcome go_to_position(BehaviourLayer& b) {
  SCENARIO_BEGIN(b.engine);
  for (;;) {
    BEHAVIOUR_FAIL_ON_FALL(b);
    if (engine_elapsed_ms(b.engine) > b.tuning.position_timeout_ms) SCENARIO_FAIL(b.engine, Reason::kTimeout);
    {
      const world::Pose2& pose = b.world->pose.mean;
      const world::Point2 at = world::to_robot_frame(pose, world::Point2{b.params.target.x, b.params.target.y});
      const float facing = world::wrap_angle(b.params.target.theta - pose.theta);
      if (distance_of(at) < b.tuning.position_tolerance && fabsf(facing) < 0.2f) break;
      walk_towards(b, at, facing, b.tuning.walk_speed);
    }
    SCENARIO_YIELD(b.engine);
  }
  stop(b);
  SCENARIO_END(b.engine);
}

// Lying on a side, first the roll onto the back (by the roll's sign: on the
// right side the right arm pushes); then on the front the front stand-up,
// else the back one (the roll ends on the back; the IMU's angles after it
// may still read a side). The front one ends on the back (motions.cpp): a
// stand-up that ends lying fails kStillDown and the role tries again.
Outcome stand_up(BehaviourLayer& b) {
  SCENARIO_BEGIN(b.engine);
  if (!fallen(b)) SCENARIO_SUCCEED(b.engine);
  if (b.world->posture == world::Posture::kFallenSide) {
    b.motion_ticket = switch_motion(*b.motion, b.world->roll > 0 ? kMotionRollOverRight : kMotionRollOverLeft);
    while (!motion_done(b)) {
      b.engine.status.progress = motion(b).ticket == b.motion_ticket ? motion(b).progress / 4 : 0;
      SCENARIO_YIELD(b.engine);
    }
    if (motion(b).outcome == Outcome::kFailed) SCENARIO_FAIL(b.engine, motion(b).reason);
    if (!fallen(b)) SCENARIO_SUCCEED(b.engine);
  }
  b.motion_ticket = switch_motion(
      *b.motion, b.world->posture == world::Posture::kFallenFront ? kMotionStandUpFront : kMotionStandUpBack);
  while (!motion_done(b)) {
    b.engine.status.progress = motion(b).ticket == b.motion_ticket ? motion(b).progress : 0;
    SCENARIO_YIELD(b.engine);
  }
  if (motion(b).outcome == Outcome::kFailed) SCENARIO_FAIL(b.engine, motion(b).reason);
  SCENARIO_END(b.engine);
}

Outcome run_scenario(BehaviourLayer& b) {
  switch (b.engine.status.scenario) {
    case kBehaviourSearchBall: return search_ball(b);
    case kBehaviourGoToBall: return go_to_ball(b);
    case kBehaviourDribble: return dribble(b);
    case kBehaviourKick: return kick(b);
    case kBehaviourBlockOpponent: return block_opponent(b);
    case kBehaviourGoToPosition: return go_to_position(b);
    case kBehaviourStandUp: return stand_up(b);
    default: return stand(b);
  }
}

}  // namespace

void behaviour_init(BehaviourLayer& layer, MotionLayer& motion, const world::WorldModel& world) {
  layer = BehaviourLayer{};
  engine_init(layer.engine, kBehaviourStand);
  layer.tuning = default_behaviour_tuning();
  layer.motion = &motion;
  layer.world = &world;
}

uint8_t switch_behaviour(BehaviourLayer& layer, uint8_t behaviour, const BehaviourParams& params) {
  if (behaviour >= kBehaviourCount) return layer.engine.status.ticket;
  mcu::CriticalSection cs;
  layer.requested = params;
  return engine_request(layer.engine, behaviour);
}

Status behaviour_status(const BehaviourLayer& layer) {
  mcu::CriticalSection cs;
  return layer.engine.status;
}

void behaviour_step(BehaviourLayer& layer, uint32_t now_ms) {
  {
    mcu::CriticalSection cs;
    if (layer.engine.requested != kNoRequest) layer.params = layer.requested;
    if (engine_take_request(layer.engine, now_ms)) layer.locals = BehaviourLayer::Locals{};
  }
  if (layer.engine.status.outcome == Outcome::kRunning) {
    const Outcome outcome = run_scenario(layer);
    mcu::CriticalSection cs;
    layer.engine.status.outcome = outcome;
  }
  // At the feet: between them or in front of the one on its side.
  layer.has_ball = layer.world->ball.known &&
                   (at_ball(layer, 0) || at_ball(layer, foot_line(layer, layer.world->ball.relative.y > 0 ? 1 : -1)));
}

}  // namespace csbp
