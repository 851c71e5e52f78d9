// CSBP's top layer (thesis 4.2.3, "Strategy"): "decides which arrangement
// of the roles is needed for the current game situation and how the robots
// should change their roles in order to avoid conflicts". The arrangement
// is chosen before the game (the server's configuration packet sets
// world.game.strategy); during the game the field players that are nearest
// the ball (by their own and the team mates' reported states) attack, the
// others defend, with a margin so that two robots do not swap back and
// forth; player 1 keeps goal. Runs only while the game is on; otherwise
// every robot stands.
#pragma once
#include <stdint.h>
#include "cm5_os/world/world_model.hpp"
#include "ids.hpp"
#include "role_layer.hpp"
#include "scenario.hpp"

namespace csbp {

constexpr float kRoleSwitchMargin = 0.3f;  // m nearer the ball before an attacker hands over

struct StrategyLayer {
  Engine engine;
  RoleLayer* role;
  const world::WorldModel* world;
  uint8_t player;  // 1..: 1 is the keeper
  uint8_t role_ticket;
  uint8_t switches;  // role changes since start, saturating
};

// The role of `player` (1..) in an arrangement before any switching.
uint8_t arranged_role(uint8_t strategy, uint8_t player);
// How many field players attack in an arrangement.
uint8_t attackers_of(uint8_t strategy);
// The role this robot should play now: the arrangement, then the conflict
// rule over the team mates' states (pure; the tests call it directly).
uint8_t choose_role(const world::WorldModel& world, uint8_t player, uint8_t current_role);

void strategy_init(StrategyLayer& layer, RoleLayer& role, const world::WorldModel& world, uint8_t player);
Status strategy_status(const StrategyLayer& layer);
void strategy_step(StrategyLayer& layer, uint32_t now_ms);

}  // namespace csbp
