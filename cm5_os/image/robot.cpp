#include "robot.hpp"

#include "cm5_os/os/event.hpp"
#include "cm5_os/os/scheduler.hpp"

namespace image {

namespace {
void discard_goals(void*, const uint16_t*) {}  // the control thread's sweep holds the bus (docs/cm5_os.md)
}

uint32_t clock_now(Clock& clock) {
  const uint16_t tick = os::ticks();
  clock.now_ms += static_cast<uint16_t>(tick - clock.last_tick);
  clock.last_tick = tick;
  return clock.now_ms;
}

void robot_init() {
  Robot& r = robot();
  world::world_init(r.world, kOwnId, world::Pose2{0.0f, 0.0f, 0.0f});
  csbp::standin_init(r.walk);
  uint16_t goals[csbp::kMotionJoints];  // the motion layer keeps its own copy
  for (uint16_t& g : goals) g = 512;
  csbp::planner_init(r.planner, r.world, csbp::standin_interface(r.walk), csbp::JointSink{nullptr, discard_goals},
                     goals, kOwnId);
  comm::station_init(r.station, kOwnId, kStatusPeriodMs,
                     comm::FieldLimits{csbp::kRoleCount, csbp::kBehaviourCount, csbp::kMotionCount,
                                       csbp::kStrategyCount});
  comm::console_line_init(r.console);
  comm::panel_init(r.panel);
  os::signal(r.ready);  // the panel
  os::signal(r.ready);  // the planner
}

// The four CSBP engines stepped top-down in one thread every motion period,
// as csbp::planner_step does (its four threads, planner_threads.cpp, need
// 928 bytes of stacks: more than the pool has left beside the bus's
// threads), on a 10 ms cycle that does not drift. One difference: the
// Strategy runs only while playing, so a role chosen by hand (terminal,
// ROLE button) holds until the game starts; the Strategy would set None.
void planner_thread(void*) {
  Robot& r = robot();
  os::wait(r.ready, os::kForever);
  uint32_t now = 0;
  uint16_t next = os::ticks();
  for (;;) {
    os::lock(r.mutex);
    if (now % csbp::kStrategyPeriodMs == 0 && r.world.game.phase == world::GamePhase::kPlaying)
      csbp::strategy_step(r.planner.strategy, now);
    if (now % csbp::kRolePeriodMs == 0) csbp::role_step(r.planner.role, now);
    if (now % csbp::kBehaviourPeriodMs == 0) csbp::behaviour_step(r.planner.behaviour, now);
    csbp::motion_step(r.planner.motion, now);
    world::world_tick(r.world, now);
    os::unlock(r.mutex);
    now += csbp::kMotionPeriodMs;
    next = static_cast<uint16_t>(next + csbp::kMotionPeriodMs);
    const int16_t left = static_cast<int16_t>(next - os::ticks());
    if (left > 0) os::sleep(static_cast<uint16_t>(left));
  }
}

}  // namespace image
