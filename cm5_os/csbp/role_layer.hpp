// CSBP's third layer (thesis 4.2.3, "Role"): Attacker, Defender and
// GoalKeeper make the high-level decisions by switching behaviours. "The
// role layer handles issues such as a fall down": whatever the role is
// doing, a fall (a behaviour failing with kFell, or the posture if no
// behaviour reports it) switches the behaviour to StandUp, and once the robot is up the role's scenario
// starts again from its beginning (the situation has changed meanwhile).
#pragma once
#include <stdint.h>
#include "behaviour_layer.hpp"
#include "cm5_os/world/world_model.hpp"
#include "ids.hpp"
#include "scenario.hpp"

namespace csbp {

// How long a fallen posture waits for the running behaviour to report the
// fall before the role acts on the posture alone.
constexpr uint16_t kFallGraceMs = 300;

struct RoleLayer {
  Engine engine;
  BehaviourLayer* behaviour;
  const world::WorldModel* world;
  uint8_t behaviour_ticket;
  bool recovering;      // standing up after a fall
  uint8_t falls;        // since start, saturating
  uint8_t stand_up_failures;
  bool lying;               // the posture is not upright ...
  bool kicking;             // the attacker's GoToBall lines the ball up for the Kick that follows
  uint32_t lying_since_ms;  // ... since then
};

void role_init(RoleLayer& layer, BehaviourLayer& behaviour, const world::WorldModel& world);
// switchRole(): from the Strategy layer.
uint8_t switch_role(RoleLayer& layer, uint8_t role);
Status role_status(const RoleLayer& layer);
void role_step(RoleLayer& layer, uint32_t now_ms);

}  // namespace csbp
