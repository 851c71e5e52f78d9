// The four CSBP layers of one robot wired together (thesis fig. 4.4): the
// Strategy switches roles, a Role behaviours, a Behaviour motions; each
// reads the world model and the status of the layer below. On the CM5 each
// engine runs on its own thread (planner_threads.cpp); planner_step runs
// them once, top-down, in one thread (the host's deterministic runs).
#pragma once
#include <stdint.h>
#include "behaviour_layer.hpp"
#include "motion_layer.hpp"
#include "role_layer.hpp"
#include "strategy_layer.hpp"

namespace csbp {

// The engines' periods on the CM5: the motion layer is the control cycle.
constexpr uint16_t kMotionPeriodMs = 10;
constexpr uint16_t kBehaviourPeriodMs = 20;
constexpr uint16_t kRolePeriodMs = 50;
constexpr uint16_t kStrategyPeriodMs = 100;

struct Planner {
  MotionLayer motion;
  BehaviourLayer behaviour;
  RoleLayer role;
  StrategyLayer strategy;
};

void planner_init(Planner& planner, world::WorldModel& world, const WalkInterface& walk, const JointSink& joints,
                  const uint16_t* initial_goals, uint8_t player);
// One motion period: every engine whose period has come, top-down.
void planner_step(Planner& planner, uint32_t now_ms);

}  // namespace csbp
