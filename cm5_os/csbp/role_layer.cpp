#include "role_layer.hpp"

#include <math.h>

#include "mcu/hal/system.hpp"

namespace csbp {

namespace {

const world::BallState& ball(const RoleLayer& r) { return r.world->ball; }

// The attacker kicks a ball this near the opponent goal (m), else dribbles.
constexpr float kKickRange = 1.5f;

void behave(RoleLayer& r, uint8_t behaviour, const BehaviourParams& params = BehaviourParams{}) {
  r.behaviour_ticket = switch_behaviour(*r.behaviour, behaviour, params);
}

bool behaviour_done(const RoleLayer& r) { return finished(behaviour_status(*r.behaviour), r.behaviour_ticket); }
bool behaviour_succeeded(const RoleLayer& r) { return behaviour_status(*r.behaviour).outcome == Outcome::kSucceeded; }

float ball_to_goal(const RoleLayer& r, const world::Point2& goal) {
  const float dx = goal.x - ball(r).field.x, dy = goal.y - ball(r).field.y;
  return sqrtf(dx * dx + dy * dy);
}

bool ball_in_own_half(const RoleLayer& r) {
  return ball(r).known && ball(r).field.x * world::own_goal(*r.world).x > 0;
}

// Behaviour after behaviour, each to its end.
#define ROLE_RUN(r, behaviour_id, ...)                    \
  do {                                                    \
    behave((r), (behaviour_id), ##__VA_ARGS__);           \
    SCENARIO_AWAIT((r).engine, behaviour_done(r));        \
  } while (0)

Outcome none(RoleLayer& r) {
  SCENARIO_BEGIN(r.engine);
  ROLE_RUN(r, kBehaviourStand);
  SCENARIO_END(r.engine);
}

// Find the ball, go to it, and dribble it towards the goal, kicking it
// once near enough.
Outcome attacker(RoleLayer& r) {
  SCENARIO_BEGIN(r.engine);
  for (;;) {
    if (!ball(r).known) {
      ROLE_RUN(r, kBehaviourSearchBall);
      continue;
    }
    // Near the goal a kick follows, the ball lined up on a foot for it;
    // decided before the approach, as the approach lines the ball up (the
    // ball's distance to the goal is the pose's: a jump of the estimate at
    // the ball would dribble a ball lined up for the kick).
    r.kicking = ball_to_goal(r, world::opponent_goal(*r.world)) < kKickRange;
    {
      BehaviourParams p{};
      p.kick = r.kicking;
      behave(r, kBehaviourGoToBall, p);
    }
    SCENARIO_AWAIT(r.engine, behaviour_done(r));
    if (!behaviour_succeeded(r)) continue;
    if (r.kicking) ROLE_RUN(r, kBehaviourKick);
    else ROLE_RUN(r, kBehaviourDribble);
  }
  SCENARIO_END(r.engine);
}

// Between the ball and the own goal; a ball in the own half is cleared.
Outcome defender(RoleLayer& r) {
  SCENARIO_BEGIN(r.engine);
  for (;;) {
    if (ball_in_own_half(r)) {
      {
        BehaviourParams p{};  // the clearance is a kick: the ball on a foot
        p.kick = true;
        behave(r, kBehaviourGoToBall, p);
      }
      SCENARIO_AWAIT(r.engine, behaviour_done(r));
      if (behaviour_succeeded(r)) ROLE_RUN(r, kBehaviourKick);
      continue;
    }
    {
      const world::Point2 goal = world::own_goal(*r.world);
      BehaviourParams p{};
      p.target = world::Pose2{0.6f * goal.x, ball(r).known ? 0.4f * ball(r).field.y : 0.0f, goal.x > 0 ? world::kPi : 0.0f};
      behave(r, kBehaviourGoToPosition, p);
    }
    SCENARIO_AWAIT(r.engine, behaviour_done(r) || ball_in_own_half(r));
    if (!ball(r).known) ROLE_RUN(r, kBehaviourSearchBall);
  }
  SCENARIO_END(r.engine);
}

// To the goal line, then block.
Outcome goal_keeper(RoleLayer& r) {
  SCENARIO_BEGIN(r.engine);
  for (;;) {
    {
      const world::Point2 goal = world::own_goal(*r.world);
      BehaviourParams p{};
      p.target = world::Pose2{goal.x + (goal.x > 0 ? -0.25f : 0.25f), 0, goal.x > 0 ? world::kPi : 0.0f};
      behave(r, kBehaviourGoToPosition, p);
    }
    SCENARIO_AWAIT(r.engine, behaviour_done(r));
    ROLE_RUN(r, kBehaviourBlockOpponent);
  }
  SCENARIO_END(r.engine);
}

Outcome run_scenario(RoleLayer& r) {
  switch (r.engine.status.scenario) {
    case kRoleAttacker: return attacker(r);
    case kRoleDefender: return defender(r);
    case kRoleGoalKeeper: return goal_keeper(r);
    default: return none(r);
  }
}

// A fall as the layer below reports it: the behaviour failed with kFell
// (the failure passed upward). The posture alone counts when no behaviour
// runs to report it, or when the one running has not within kFallGraceMs.
bool fell(RoleLayer& r) {
  const Status b = behaviour_status(*r.behaviour);
  if (b.ticket == r.behaviour_ticket && b.outcome == Outcome::kFailed && b.reason == Reason::kFell) return true;
  if (r.world->posture == world::Posture::kUpright) {
    r.lying = false;
    return false;
  }
  if (!r.lying) {
    r.lying = true;
    r.lying_since_ms = r.engine.now_ms;
  }
  return b.outcome != Outcome::kRunning || r.engine.now_ms - r.lying_since_ms > kFallGraceMs;
}

// The fall path: StandUp until it succeeds, then the role again from its start.
void recover(RoleLayer& r) {
  if (!r.recovering) {
    r.recovering = true;
    if (r.falls < 0xFF) ++r.falls;
    behave(r, kBehaviourStandUp);
    return;
  }
  if (!behaviour_done(r)) return;
  if (behaviour_succeeded(r) && r.world->posture == world::Posture::kUpright) {
    r.recovering = false;
    r.lying = false;
    r.engine.resume = 0;
    return;
  }
  if (r.stand_up_failures < 0xFF) ++r.stand_up_failures;
  behave(r, kBehaviourStandUp);  // and again
}

}  // namespace

void role_init(RoleLayer& layer, BehaviourLayer& behaviour, const world::WorldModel& world) {
  layer = RoleLayer{};
  engine_init(layer.engine, kRoleNone);
  layer.behaviour = &behaviour;
  layer.world = &world;
}

uint8_t switch_role(RoleLayer& layer, uint8_t role) {
  if (role >= kRoleCount) return layer.engine.status.ticket;
  mcu::CriticalSection cs;
  return engine_request(layer.engine, role);
}

Status role_status(const RoleLayer& layer) {
  mcu::CriticalSection cs;
  return layer.engine.status;
}

void role_step(RoleLayer& layer, uint32_t now_ms) {
  {
    mcu::CriticalSection cs;
    engine_take_request(layer.engine, now_ms);
  }
  if (layer.engine.status.outcome != Outcome::kRunning) return;
  if (layer.recovering || fell(layer)) {
    recover(layer);
    return;
  }
  const Outcome outcome = run_scenario(layer);
  mcu::CriticalSection cs;
  layer.engine.status.outcome = outcome;
}

}  // namespace csbp
