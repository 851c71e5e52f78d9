// The fall scenario on the CM5's threads, the same code for the ATmega128
// image (main.cpp, in simavr) and the host backend (tests/unit/
// csbp_threads_test.cpp): the robot an attacker at the ball, the four CSBP
// engines on their threads, and a feeder thread that plays the vision (the
// ball's bearing from the pose estimate, every 100 ms) and the IMU: it
// makes the robot fall a third into its kick and lets it come up at 80 %
// of the stand-up. Every 10 ms it notes the milestones in the report (a
// layer's failure shows until the layer above reacts, 50 ms at most).
#pragma once
#include <math.h>
#include <stdint.h>

#include "cm5_os/csbp/planner_threads.hpp"
#include "cm5_os/csbp/walk_standin.hpp"
#include "report.hpp"

struct FallScenario {
  world::WorldModel world;
  csbp::WalkStandIn walk;
  csbp::Planner planner;
  csbp::PlannerThreads threads;
  os::Mutex world_mutex;
  uint16_t goals[csbp::kMotionJoints];
  volatile Cm5CsbpReport* report;
};

constexpr uint16_t kFeederStackBytes = 256;
constexpr world::Point2 kFallScenarioBall{1.75f, -0.03f};

inline void fall_scenario_write_goals(void*, const uint16_t*) {}  // the bus master's sync write: not here

inline void fall_scenario_feeder(void* arg) {
  FallScenario& s = *static_cast<FallScenario*>(arg);
  volatile Cm5CsbpReport& report = *s.report;
  uint32_t now_ms = 0;
  uint8_t kick_ticket = 0;
  for (;;) {
    os::sleep(10);
    now_ms += 10;
    os::lock(s.world_mutex);
    if (now_ms % 100 == 0) {
      world::Percept p{};
      const world::Point2 r = world::to_robot_frame(s.world.pose.mean, kFallScenarioBall);
      p.ball = world::BallSighting{true, atan2f(r.y, r.x), sqrtf(r.x * r.x + r.y * r.y)};
      world::world_on_percept(s.world, p, now_ms);
      world::world_tick(s.world, now_ms);
    }
    const csbp::Status m = csbp::motion_status(s.planner.motion);
    const csbp::Status b = csbp::behaviour_status(s.planner.behaviour);
    const bool kick = m.scenario == csbp::kMotionKickLeft || m.scenario == csbp::kMotionKickRight;
    if (!report.kick_started && kick && b.scenario == csbp::kBehaviourKick && m.progress > 30) {
      report.kick_started = 1;
      report.kick_progress_at_fall = m.progress;
      world::world_on_attitude(s.world, 1.4f, 0.0f);
    }
    if (report.kick_started && b.scenario == csbp::kBehaviourKick && b.outcome == csbp::Outcome::kFailed &&
        b.reason == csbp::Reason::kFell)
      report.kick_failed_fell = 1;
    if (report.kick_failed_fell && m.scenario == csbp::kMotionStandUpFront) {
      report.stand_up_started = 1;
      if (m.progress > 80) world::world_on_attitude(s.world, 0.1f, 0.0f);
    }
    if (report.stand_up_started && !s.planner.role.recovering && s.planner.role.falls == 1) {
      if (!report.recovered) kick_ticket = m.ticket;
      report.recovered = 1;
    }
    if (report.recovered && kick && m.outcome == csbp::Outcome::kSucceeded && m.ticket != kick_ticket)
      report.kicked_after = 1;
    report.stack_used[kStackMotion] = os::stack_used(s.threads.motion);
    report.stack_used[kStackBehaviour] = os::stack_used(s.threads.behaviour);
    report.stack_used[kStackRole] = os::stack_used(s.threads.role);
    report.stack_used[kStackStrategy] = os::stack_used(s.threads.strategy);
    report.stack_used[kStackFeeder] = os::stack_used(os::current());
    report.overflows = os::stack_overflows();
    report.role = csbp::role_status(s.planner.role).scenario;
    report.behaviour = b.scenario;
    report.motion = m.scenario;
    report.motion_outcome = static_cast<uint8_t>(m.outcome);
    report.pose_x_mm = static_cast<int16_t>(s.world.pose.mean.x * 1000);
    report.ball_x_mm = static_cast<int16_t>(s.world.ball.relative.x * 1000);
    report.ball_known = s.world.ball.known;
    report.posture = static_cast<uint8_t>(s.world.posture);
    report.now_ms_low = static_cast<uint16_t>(now_ms);
    os::unlock(s.world_mutex);
  }
}

// After os::init(): the world, the planner as an attacker, its four threads
// and the feeder.
inline void fall_scenario_start(FallScenario& s, volatile Cm5CsbpReport& report) {
  s.report = &report;
  world::world_init(s.world, 3, world::Pose2{1.6f, 0.0f, 0.0f});
  s.world.game.phase = world::GamePhase::kPlaying;
  csbp::standin_init(s.walk);
  for (uint16_t& g : s.goals) g = 512;
  csbp::planner_init(s.planner, s.world, csbp::standin_interface(s.walk),
                     csbp::JointSink{nullptr, fall_scenario_write_goals}, s.goals, 3);
  csbp::switch_role(s.planner.role, csbp::kRoleAttacker);
  report.threads_ok = csbp::planner_start_threads(s.planner, s.world_mutex, s.threads) &&
                      os::create(fall_scenario_feeder, &s, 5, kFeederStackBytes) != os::kNoThread;
  report.stack_size[kStackMotion] = csbp::kMotionStackBytes;
  report.stack_size[kStackBehaviour] = csbp::kBehaviourStackBytes;
  report.stack_size[kStackRole] = csbp::kRoleStackBytes;
  report.stack_size[kStackStrategy] = csbp::kStrategyStackBytes;
  report.stack_size[kStackFeeder] = kFeederStackBytes;
}
