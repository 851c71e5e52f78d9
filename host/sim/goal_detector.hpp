// Whether the ball is in a goal, from the physics: the whole ball beyond the
// goal line (its far edge, the line being part of the field: RoboCup's "the
// whole of the ball has passed over the goal line"), between the posts'
// inner faces and under the crossbar. robot_sim's attacker run stops there.
#pragma once
#include "host/world/field.hpp"

namespace host {

enum class GoalSide { kNone, kYellow, kBlue };

// `ball` is the ball's centre (field frame, m).
GoalSide ball_in_goal(const world::FieldGeometry& field, const double ball[3]);

}  // namespace host
