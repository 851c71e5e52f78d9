#include "motion_layer.hpp"

#include "mcu/hal/system.hpp"

namespace csbp {

namespace {

bool fallen(const MotionLayer& m) { return m.world->posture != world::Posture::kUpright; }

void set_walk(MotionLayer& m, const WalkVelocity& v) { m.walk.set_velocity(m.walk.context, v); }

bool is_stand_up(uint8_t motion) { return motion == kMotionStandUpFront || motion == kMotionStandUpBack; }
// Started lying: the stand-ups and the roll from a side onto the back.
bool is_roll(uint8_t motion) { return motion == kMotionRollOverLeft || motion == kMotionRollOverRight; }
bool from_the_ground(uint8_t motion) { return is_stand_up(motion) || is_roll(motion); }
// Meant to end on the ground: the dives and the roll.
bool onto_the_ground(uint8_t motion) {
  return motion == kMotionDiveLeft || motion == kMotionDiveRight || is_roll(motion);
}

Outcome stand(MotionLayer& m) {
  SCENARIO_BEGIN(m.engine);
  set_walk(m, WalkVelocity{0, 0, 0});
  SCENARIO_AWAIT(m.engine, m.walk.is_standing(m.walk.context) || fallen(m));
  if (fallen(m)) SCENARIO_FAIL(m.engine, Reason::kFell);
  SCENARIO_END(m.engine);
}

// Runs until switched; a fall ends it.
Outcome walk(MotionLayer& m) {
  SCENARIO_BEGIN(m.engine);
  for (;;) {
    if (fallen(m)) {
      set_walk(m, WalkVelocity{0, 0, 0});
      SCENARIO_FAIL(m.engine, Reason::kFell);
    }
    set_walk(m, m.params.walk);
    SCENARIO_YIELD(m.engine);
  }
  SCENARIO_END(m.engine);
}

// A static motion: stop walking, then the keyframes. A kick that ends on
// the ground failed (kFell); a stand-up that does not end upright too
// (kStillDown); a dive and the roll onto the back are meant to end on the
// ground.
Outcome play(MotionLayer& m) {
  SCENARIO_BEGIN(m.engine);
  set_walk(m, WalkVelocity{0, 0, 0});
  SCENARIO_AWAIT(m.engine, m.walk.is_standing(m.walk.context) || from_the_ground(m.engine.status.scenario) || fallen(m));
  if (fallen(m) && !from_the_ground(m.engine.status.scenario)) SCENARIO_FAIL(m.engine, Reason::kFell);
  player_start(m.player, m.goals);
  m.playing = true;
  while (player_step(m.player, motion_clip(m.engine.status.scenario), m.cycle_ms, m.goals)) {
    m.joints.write_goals(m.joints.context, m.goals);
    m.engine.status.progress = player_progress(m.player, motion_clip(m.engine.status.scenario));
    if (fallen(m) && !from_the_ground(m.engine.status.scenario) && !onto_the_ground(m.engine.status.scenario))
      SCENARIO_FAIL(m.engine, Reason::kFell);
    SCENARIO_YIELD(m.engine);
  }
  m.joints.write_goals(m.joints.context, m.goals);
  if (is_stand_up(m.engine.status.scenario) && fallen(m)) SCENARIO_FAIL(m.engine, Reason::kStillDown);
  SCENARIO_END(m.engine);
}

Outcome run_scenario(MotionLayer& m) {
  switch (m.engine.status.scenario) {
    case kMotionStand: return stand(m);
    case kMotionWalk: return walk(m);
    default: return play(m);
  }
}

}  // namespace

void motion_init(MotionLayer& layer, world::WorldModel& world, const WalkInterface& walk, const JointSink& joints,
                 uint16_t cycle_ms, const uint16_t* initial_goals) {
  layer = MotionLayer{};
  engine_init(layer.engine, kMotionStand);
  layer.world = &world;
  layer.walk = walk;
  layer.joints = joints;
  layer.cycle_ms = cycle_ms;
  for (uint8_t j = 0; j < kMotionJoints; ++j) layer.goals[j] = initial_goals[j];
}

uint8_t switch_motion(MotionLayer& layer, uint8_t motion, const MotionParams& params) {
  if (motion >= kMotionCount) return layer.engine.status.ticket;  // no such motion: nothing changes
  mcu::CriticalSection cs;
  layer.requested = params;
  return engine_request(layer.engine, motion);
}

Status motion_status(const MotionLayer& layer) {
  mcu::CriticalSection cs;
  return layer.engine.status;
}

float motion_foot_offset(const MotionLayer& layer) {
  return layer.walk.foot_offset ? layer.walk.foot_offset(layer.walk.context) : kHipHalfWidth;
}

void motion_step(MotionLayer& layer, uint32_t now_ms) {
  {
    mcu::CriticalSection cs;
    if (layer.engine.requested != kNoRequest) layer.params = layer.requested;
    if (engine_take_request(layer.engine, now_ms)) layer.playing = false;
  }
  if (layer.engine.status.outcome == Outcome::kRunning) {
    const Outcome outcome = run_scenario(layer);
    mcu::CriticalSection cs;
    layer.engine.status.outcome = outcome;
  }
  // The walking engine runs every cycle (also while a static motion waits
  // for it to stop) but while a static motion plays and owns the joints.
  if (!layer.playing || layer.engine.status.outcome != Outcome::kRunning)
    layer.walk.control_cycle(layer.walk.context, layer.cycle_ms);
  world::Odometry step;
  while (layer.walk.take_step(layer.walk.context, step)) world::world_on_odometry(*layer.world, step);
}

}  // namespace csbp
