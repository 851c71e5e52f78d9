#include "planner.hpp"

namespace csbp {

void planner_init(Planner& planner, world::WorldModel& world, const WalkInterface& walk, const JointSink& joints,
                  const uint16_t* initial_goals, uint8_t player) {
  motion_init(planner.motion, world, walk, joints, kMotionPeriodMs, initial_goals);
  behaviour_init(planner.behaviour, planner.motion, world);
  role_init(planner.role, planner.behaviour, world);
  strategy_init(planner.strategy, planner.role, world, player);
}

void planner_step(Planner& planner, uint32_t now_ms) {
  if (now_ms % kStrategyPeriodMs == 0) strategy_step(planner.strategy, now_ms);
  if (now_ms % kRolePeriodMs == 0) role_step(planner.role, now_ms);
  if (now_ms % kBehaviourPeriodMs == 0) behaviour_step(planner.behaviour, now_ms);
  motion_step(planner.motion, now_ms);
}

}  // namespace csbp
