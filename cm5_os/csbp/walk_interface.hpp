// Where the walking engine plugs into the Motion layer (thesis 4.2.3: "the
// higher layer only activates the Walking motion with a set of parameters.
// The required control and stabilization process is performed internally
// in the Motion layer"). Function pointers and a context, not virtual
// calls: the engine on branch `walk` (cm5_os/walk), or walk_standin here.
#pragma once
#include <stdint.h>
#include "cm5_os/world/pose_ekf.hpp"

namespace csbp {

struct WalkVelocity {
  float vx, vy, vyaw;  // m/s forward, m/s left, rad/s
};

struct WalkInterface {
  void* context;
  // The velocity to walk at; zero stops at the next double support.
  void (*set_velocity)(void* context, const WalkVelocity& velocity);
  // One control cycle of the walking engine (its joint goals to the bus).
  void (*control_cycle)(void* context, uint16_t dt_ms);
  // Stopped with both feet down: a static motion may start.
  bool (*is_standing)(void* context);
  // The displacement of a step that ended since the last call (odometry
  // for the world model); false if none did.
  bool (*take_step)(void* context, world::Odometry& step);
  // Each foot's centre from the robot's centre line now (m): the hips'
  // half-width, plus the legs rolled out when the walk puts the feet apart
  // (cm5_os/walk's `width`). The Behavior layer lines the ball up on a foot
  // with it (the walking kick). Null: the walk does not tell, the feet are
  // taken at the hips' width (kHipHalfWidth).
  float (*foot_offset)(void* context);
};

// The 2009 robot's hips, 130 mm apart (cm5_os/walk/dh.hpp's kFumanoid2009Leg).
constexpr float kHipHalfWidth = 0.065f;

// Where the joint goals of a static motion go each control cycle (the bus
// master's sync write).
struct JointSink {
  void* context;
  void (*write_goals)(void* context, const uint16_t* goals);  // kMotionJoints goals
};

}  // namespace csbp
