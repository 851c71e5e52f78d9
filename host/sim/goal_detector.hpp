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

namespace host {

// The referee (our simplification of the 2009 kid-size rules): a ball
// wholly over a touch line goes back onto that line 1 m nearer the blue
// goal (the attacker, who plays towards yellow, put it out); one over a goal
// line but not in the goal goes back 1 m inside the field on the goal
// line's side, at most 1.5 m from the centre line's axis. False (and `ball`
// unchanged) while it is in play.
bool ball_back_in(const world::FieldGeometry& field, double ball[2]);

}  // namespace host
