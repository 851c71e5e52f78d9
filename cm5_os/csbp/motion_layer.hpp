// CSBP's bottom layer (thesis 4.2.3, "Motion"): walking through the
// walking interface, and the static motions played from keyframes. Inputs:
// the world model's posture (a fall ends a walk or a kick). Feedback: the
// walking engine's step reports go into the world model as odometry.
#pragma once
#include <stdint.h>
#include "cm5_os/world/world_model.hpp"
#include "ids.hpp"
#include "keyframe.hpp"
#include "scenario.hpp"
#include "walk_interface.hpp"

namespace csbp {

struct MotionParams {
  WalkVelocity walk;  // kMotionWalk
};

struct MotionLayer {
  Engine engine;
  MotionParams requested, params;
  WalkInterface walk;
  JointSink joints;
  world::WorldModel* world;
  uint16_t cycle_ms;
  uint16_t goals[kMotionJoints];  // as last written
  Player player;                  // the static motion's
  bool playing;                   // a static motion owns the joints (the walk is stopped)
};

void motion_init(MotionLayer& layer, world::WorldModel& world, const WalkInterface& walk, const JointSink& joints,
                 uint16_t cycle_ms, const uint16_t* initial_goals);
// switchMotion(): from the Behavior layer. Returns the run's ticket.
uint8_t switch_motion(MotionLayer& layer, uint8_t motion, const MotionParams& params = MotionParams{});
Status motion_status(const MotionLayer& layer);
// Each foot's centre from the robot's centre line now (m): the walk's
// (WalkInterface::foot_offset), or the hips' half-width if it does not tell.
float motion_foot_offset(const MotionLayer& layer);
// One control cycle, on the motion engine's thread.
void motion_step(MotionLayer& layer, uint32_t now_ms);

}  // namespace csbp
