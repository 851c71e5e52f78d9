#include "ids.hpp"

namespace csbp {

const char* motion_name(uint8_t id) {
  switch (id) {
    case kMotionStand: return "Stand";
    case kMotionWalk: return "Walk";
    case kMotionKickLeft: return "KickLeft";
    case kMotionKickRight: return "KickRight";
    case kMotionStandUpFront: return "StandUpFront";
    case kMotionStandUpBack: return "StandUpBack";
    case kMotionDiveLeft: return "DiveLeft";
    case kMotionDiveRight: return "DiveRight";
    case kMotionRollOverLeft: return "RollOverLeft";
    case kMotionRollOverRight: return "RollOverRight";
    default: return "?";
  }
}

const char* behaviour_name(uint8_t id) {
  switch (id) {
    case kBehaviourStand: return "Stand";
    case kBehaviourSearchBall: return "SearchBall";
    case kBehaviourGoToBall: return "GoToBall";
    case kBehaviourDribble: return "Dribble";
    case kBehaviourKick: return "Kick";
    case kBehaviourBlockOpponent: return "BlockOpponent";
    case kBehaviourGoToPosition: return "GoToPosition";
    case kBehaviourStandUp: return "StandUp";
    default: return "?";
  }
}

const char* role_name(uint8_t id) {
  switch (id) {
    case kRoleNone: return "None";
    case kRoleAttacker: return "Attacker";
    case kRoleDefender: return "Defender";
    case kRoleGoalKeeper: return "GoalKeeper";
    default: return "?";
  }
}

}  // namespace csbp
