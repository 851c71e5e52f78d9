// CSBP's third layer (thesis 4.2.3, "Role"): Attacker, Defender and
// GoalKeeper make the high-level decisions by switching behaviours. "The
// role layer handles issues such as a fall down": whatever the role is
// doing, a fall (the posture, or a behaviour failing with kFell) switches
// the behaviour to StandUp, and once the robot is up the role's scenario
// starts again from its beginning (the situation has changed meanwhile).
#pragma once
#include <stdint.h>
#include "behaviour_layer.hpp"
#include "cm5_os/world/world_model.hpp"
#include "ids.hpp"
#include "scenario.hpp"

namespace csbp {

struct RoleLayer {
  Engine engine;
  BehaviourLayer* behaviour;
  const world::WorldModel* world;
  uint8_t behaviour_ticket;
  bool recovering;      // standing up after a fall
  uint8_t falls;        // since start, saturating
  uint8_t stand_up_failures;
};

void role_init(RoleLayer& layer, BehaviourLayer& behaviour, const world::WorldModel& world);
// switchRole(): from the Strategy layer.
uint8_t switch_role(RoleLayer& layer, uint8_t role);
Status role_status(const RoleLayer& layer);
void role_step(RoleLayer& layer, uint32_t now_ms);

}  // namespace csbp
