// The scenarios of each CSBP layer (thesis 4.2.3), as the status packets
// carry them (cm5_os/comm: role, behaviour, motion).
#pragma once
#include <stdint.h>

namespace csbp {

enum MotionId : uint8_t {
  kMotionStand,         // idle: stop walking and stand
  kMotionWalk,          // the walking engine at a velocity
  kMotionKickLeft,      // static motions, played from keyframes
  kMotionKickRight,
  kMotionStandUpFront,  // from lying on the belly
  kMotionStandUpBack,
  kMotionDiveLeft,      // the goal keeper's
  kMotionDiveRight,
  kMotionRollOverLeft,  // from lying on the left side onto the back (StandUp's first part)
  kMotionRollOverRight,
  kMotionCount,
};

enum BehaviourId : uint8_t {
  kBehaviourStand,      // idle
  kBehaviourSearchBall,
  kBehaviourGoToBall,
  kBehaviourDribble,
  kBehaviourKick,
  kBehaviourBlockOpponent,
  kBehaviourGoToPosition,
  kBehaviourStandUp,
  kBehaviourCount,
};

enum RoleId : uint8_t {
  kRoleNone,  // idle: stand (before and after the game)
  kRoleAttacker,
  kRoleDefender,
  kRoleGoalKeeper,
  kRoleCount,
};

// The arrangements of roles, chosen before the game (thesis 4.2.3: "game
// strategy is set manually before the game start").
enum StrategyId : uint8_t {
  kStrategyBalanced,   // keeper, defender, attacker
  kStrategyOffensive,  // keeper, two attackers
  kStrategyDefensive,  // keeper, two defenders
  kStrategyCount,
};

const char* motion_name(uint8_t id);
const char* behaviour_name(uint8_t id);
const char* role_name(uint8_t id);

}  // namespace csbp
