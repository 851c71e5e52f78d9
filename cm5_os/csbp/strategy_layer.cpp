#include "strategy_layer.hpp"

#include <math.h>

#include "mcu/hal/system.hpp"

namespace csbp {

uint8_t arranged_role(uint8_t strategy, uint8_t player) {
  if (player <= 1) return kRoleGoalKeeper;
  switch (strategy) {
    case kStrategyOffensive: return kRoleAttacker;
    case kStrategyDefensive: return kRoleDefender;
    default: return player == 2 ? kRoleDefender : kRoleAttacker;  // balanced: 2 defends, 3 attacks
  }
}

uint8_t attackers_of(uint8_t strategy) {
  switch (strategy) {
    case kStrategyOffensive: return 2;
    case kStrategyDefensive: return 0;
    default: return 1;
  }
}

namespace {

constexpr float kNoBall = 1e6f;

float distance(float dx, float dy) { return sqrtf(dx * dx + dy * dy); }

}  // namespace

uint8_t choose_role(const world::WorldModel& world, uint8_t player, uint8_t current_role) {
  const uint8_t arranged = arranged_role(world.game.strategy, player);
  if (arranged == kRoleGoalKeeper) return arranged;
  const uint8_t attackers = attackers_of(world.game.strategy);
  if (attackers == 0) return arranged;
  // The own distance to the ball, and a mate's: an attacker keeps its role
  // unless another is nearer by the margin.
  const float own = world.ball.known ? distance(world.ball.relative.x, world.ball.relative.y) : kNoBall;
  const float own_rank = own - (current_role == kRoleAttacker ? kRoleSwitchMargin : 0.0f);
  uint8_t nearer = 0, field_mates = 0;
  for (const world::TeamMate& m : world.mates) {
    if (!m.valid || m.fallen || m.role == kRoleGoalKeeper) continue;
    ++field_mates;
    const float theirs = m.ball_seen ? distance(m.ball.x - m.pose.x, m.ball.y - m.pose.y) : kNoBall;
    const float their_rank = theirs - (m.role == kRoleAttacker ? kRoleSwitchMargin : 0.0f);
    if (their_rank < own_rank || (their_rank == own_rank && m.id < world.own_id)) ++nearer;
  }
  // Without the ball a robot keeps attacking, or defends while a mate may
  // attack; the only field player up attacks (it must find the ball: found
  // by the attacker in robot_sim, docs/playing.md).
  if (own >= kNoBall)
    return nearer < attackers && (current_role == kRoleAttacker || field_mates == 0) ? kRoleAttacker : kRoleDefender;
  return nearer < attackers ? kRoleAttacker : kRoleDefender;
}

namespace {

void play_role(StrategyLayer& s, uint8_t role) {
  if (role_status(*s.role).scenario == role) return;
  s.role_ticket = switch_role(*s.role, role);
  if (s.switches < 0xFF) ++s.switches;
}

// The one strategy scenario: the arrangement, re-decided every step.
Outcome play(StrategyLayer& s) {
  SCENARIO_BEGIN(s.engine);
  for (;;) {
    if (s.world->game.phase != world::GamePhase::kPlaying) play_role(s, kRoleNone);
    else play_role(s, choose_role(*s.world, s.player, role_status(*s.role).scenario));
    SCENARIO_YIELD(s.engine);
  }
  SCENARIO_END(s.engine);
}

}  // namespace

void strategy_init(StrategyLayer& layer, RoleLayer& role, const world::WorldModel& world, uint8_t player) {
  layer = StrategyLayer{};
  engine_init(layer.engine, 0);
  layer.engine.status.outcome = Outcome::kRunning;  // the strategy always runs
  layer.role = &role;
  layer.world = &world;
  layer.player = player;
}

Status strategy_status(const StrategyLayer& layer) {
  mcu::CriticalSection cs;
  return layer.engine.status;
}

void strategy_step(StrategyLayer& layer, uint32_t now_ms) {
  layer.engine.now_ms = now_ms;
  layer.engine.status.scenario = layer.world->game.strategy;
  const Outcome outcome = play(layer);
  mcu::CriticalSection cs;
  layer.engine.status.outcome = outcome;
}

}  // namespace csbp
