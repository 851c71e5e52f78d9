// The built-in static motions (cm5_os/csbp/motions.cpp) in the 2009 robot's
// joint frame: every goal of every frame inside its joint's mechanical
// range (host/world/robot_model.cpp). A goal past a stop only pins the joint
// there: the kicks and stand-ups once bent the knees the wrong way (-40
// deg against the range -5..130) and the robot never folded.
#include <gtest/gtest.h>
#include <cmath>
#include "cm5_os/csbp/ids.hpp"
#include "cm5_os/csbp/keyframe.hpp"
#include "host/models/servo_model.hpp"
#include "host/world/robot_model.hpp"

namespace {

TEST(BuiltInMotions, EveryGoalIsInsideItsJointsRange) {
  const host::world::RobotModel model = host::world::fumanoid2009();
  int checked = 0;
  for (uint8_t motion = 0; motion < csbp::kMotionCount; ++motion) {
    const csbp::Clip clip = csbp::motion_clip(motion);
    for (uint8_t f = 0; f < clip.count; ++f)
      for (uint8_t j = 0; j < csbp::kMotionJoints; ++j) {
        const uint16_t goal = clip.frames[f].goal[j];
        if (goal == csbp::kKeepJoint) continue;
        const uint8_t id = static_cast<uint8_t>(j + 1);
        for (const auto& body : model.bodies) {
          if (body.servo_id != id) continue;
          const double angle = host::models::counts_to_angle(goal);
          EXPECT_GE(angle, body.min_rad - 1e-9) << csbp::motion_name(motion) << " frame " << int(f) << " " << body.name;
          EXPECT_LE(angle, body.max_rad + 1e-9) << csbp::motion_name(motion) << " frame " << int(f) << " " << body.name;
          ++checked;
        }
      }
  }
  EXPECT_GT(checked, 8 * 3 * 20);  // eight clips of several frames, 20 joints each
}

// The crouch the clips start and end in is the walk's: hip pitch -a, knees
// +2a in all, ankle pitch -a (host/sim/robot_script.hpp), foot flat.
TEST(BuiltInMotions, TheCrouchBendsLikeTheRobotsLegs) {
  const csbp::Clip kick = csbp::motion_clip(csbp::kMotionKickLeft);
  ASSERT_GT(kick.count, 1);
  const csbp::Keyframe& last = kick.frames[kick.count - 1];
  for (uint8_t first : {0, 7}) {
    const double hip = host::models::counts_to_angle(last.goal[first + 2]);
    const double knees = host::models::counts_to_angle(last.goal[first + 3]) + host::models::counts_to_angle(last.goal[first + 4]);
    const double ankle = host::models::counts_to_angle(last.goal[first + 5]);
    EXPECT_LT(hip, -0.2);
    EXPECT_NEAR(knees, -2 * hip, 0.02);
    EXPECT_NEAR(ankle, hip, 0.02);
  }
}

}  // namespace
