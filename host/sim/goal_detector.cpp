#include "goal_detector.hpp"

#include <cmath>

namespace host {

GoalSide ball_in_goal(const world::FieldGeometry& g, const double ball[3]) {
  const double r = g.ball_diameter / 2;
  const double beyond = std::fabs(ball[0]) - r - (g.length / 2 + g.line_width / 2);
  const bool between = std::fabs(ball[1]) + r < g.goal_width / 2;  // inside the posts' inner faces
  const bool under = ball[2] + r < g.goal_height;
  const bool inside = std::fabs(ball[0]) < g.length / 2 + g.goal_depth;  // not behind the back wall
  if (beyond <= 0 || !between || !under || !inside) return GoalSide::kNone;
  return ball[0] > 0 ? GoalSide::kYellow : GoalSide::kBlue;
}

}  // namespace host
