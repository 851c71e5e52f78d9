#include "planner_threads.hpp"

namespace csbp {

namespace {

template <typename Layer, void (*Step)(Layer&, uint32_t)>
void step_as(void* layer, uint32_t now_ms) {
  Step(*static_cast<Layer*>(layer), now_ms);
}

// The 16-bit tick extended to 32 bits by its differences.
void engine_thread(void* arg) {
  LayerThread& t = *static_cast<LayerThread*>(arg);
  uint32_t now_ms = 0;
  uint16_t last_tick = os::ticks();
  for (;;) {
    const uint16_t tick = os::ticks();
    now_ms += static_cast<uint16_t>(tick - last_tick);
    last_tick = tick;
    os::lock(*t.world_mutex);
    t.step(t.layer, now_ms);
    os::unlock(*t.world_mutex);
    os::sleep(t.period_ms);
  }
}

}  // namespace

bool planner_start_threads(Planner& planner, os::Mutex& world_mutex, PlannerThreads& threads) {
  threads.layers[0] = {step_as<MotionLayer, motion_step>, &planner.motion, kMotionPeriodMs, &world_mutex};
  threads.layers[1] = {step_as<BehaviourLayer, behaviour_step>, &planner.behaviour, kBehaviourPeriodMs, &world_mutex};
  threads.layers[2] = {step_as<RoleLayer, role_step>, &planner.role, kRolePeriodMs, &world_mutex};
  threads.layers[3] = {step_as<StrategyLayer, strategy_step>, &planner.strategy, kStrategyPeriodMs, &world_mutex};
  threads.motion = os::create(engine_thread, &threads.layers[0], 6, kMotionStackBytes);
  threads.behaviour = os::create(engine_thread, &threads.layers[1], 4, kBehaviourStackBytes);
  threads.role = os::create(engine_thread, &threads.layers[2], 3, kRoleStackBytes);
  threads.strategy = os::create(engine_thread, &threads.layers[3], 2, kStrategyStackBytes);
  return threads.motion != os::kNoThread && threads.behaviour != os::kNoThread && threads.role != os::kNoThread &&
         threads.strategy != os::kNoThread;
}

}  // namespace csbp
