#include "goal_detector.hpp"

#include <algorithm>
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

namespace host {

bool ball_back_in(const world::FieldGeometry& g, double ball[2]) {
  const double r = g.ball_diameter / 2, hx = g.length / 2, hy = g.width / 2, lw = g.line_width / 2;
  if (std::fabs(ball[1]) - r > hy + lw) {
    ball[1] = ball[1] > 0 ? hy : -hy;
    ball[0] = std::max(-hx, std::min(hx, ball[0]) - 1.0);
    return true;
  }
  if (std::fabs(ball[0]) - r > hx + lw) {
    ball[0] = ball[0] > 0 ? hx - 1.0 : -hx + 1.0;
    ball[1] = std::max(-1.5, std::min(1.5, ball[1]));
    return true;
  }
  return false;
}

}  // namespace host
