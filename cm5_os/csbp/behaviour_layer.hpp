// CSBP's second layer (thesis 4.2.3, "Behavior"): the skills of a soccer
// player, made of motions with their parameters: SearchBall, GoToBall,
// Dribble, Kick, BlockOpponent, and the helpers GoToPosition and StandUp.
// Inputs: the world model (the ball relative to the robot, the pose, the
// posture) and the Motion layer's status; the switch calls go down to it.
// Feedback upward: the status, and whether the robot has the ball.
#pragma once
#include <stdint.h>
#include "cm5_os/world/world_model.hpp"
#include "ids.hpp"
#include "motion_layer.hpp"
#include "scenario.hpp"

namespace csbp {

struct BehaviourParams {
  world::Pose2 target;  // kBehaviourGoToPosition: where, facing where (field frame)
  // kBehaviourGoToBall: the Kick follows, so the ball is lined up in front
  // of a foot (its centre over the foot's inner edge: the foot's
  // motion_foot_offset off the robot's centre line, less 5 cm), not between
  // the feet (the Dribble's).
  bool kick;
};

// The tuning of the skills, in one place.
struct BehaviourTuning {
  float walk_speed;        // m/s, the fastest approach
  float turn_speed;        // rad/s
  float search_turn;       // rad/s while searching
  uint32_t search_timeout_ms;
  float at_ball_distance;  // m: close enough to kick or dribble
  float at_ball_bearing;   // rad
  float dribble_lost_distance;  // m: the ball got away
  float dribble_done_distance;  // m from the opponent goal
  float position_tolerance;     // m
  uint32_t position_timeout_ms;
  float dive_distance;     // m: a ball this close and coming ...
  float dive_speed;        // m/s: ... this fast makes the keeper dive
  // 0: Kick plays the keyframe kick (motions.cpp). Otherwise a walking kick
  // (robot_sim's attacker, docs/playing.md): this long at kick_speed
  // through the ball towards the goal's centre.
  uint16_t kick_walk_ms;
  float kick_speed;        // m/s
};
BehaviourTuning default_behaviour_tuning();

struct BehaviourLayer {
  Engine engine;
  BehaviourParams requested, params;
  BehaviourTuning tuning;
  MotionLayer* motion;
  const world::WorldModel* world;
  uint8_t motion_ticket;
  bool has_ball;  // feedback for the Role layer: the ball at the feet
  union Locals {
    struct {
      float last_distance;  // the smoothed distance at last_ms
      uint32_t last_ms;
      float distance;       // the ball's distance, smoothed (kBlockSmoothing a step)
      uint8_t coming;       // windows in a row the ball came nearer fast
    } block;
    struct {
      float start_distance;
      int8_t foot;  // +1 the left, -1 the right (for a kick), 0 between the feet
    } approach;
    struct {
      int8_t foot;  // the kicking foot: +1 the left, -1 the right
    } kick;
  } locals;
};

void behaviour_init(BehaviourLayer& layer, MotionLayer& motion, const world::WorldModel& world);
// switchBehavior(): from the Role layer. Returns the run's ticket.
uint8_t switch_behaviour(BehaviourLayer& layer, uint8_t behaviour, const BehaviourParams& params = BehaviourParams{});
Status behaviour_status(const BehaviourLayer& layer);
void behaviour_step(BehaviourLayer& layer, uint32_t now_ms);

}  // namespace csbp
