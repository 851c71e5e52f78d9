// The top-down picture of a run on the field: the carpet, the white lines
// and the centre circle, both goals and the poles, the robot's path (the
// true trunk and the world model's estimate) and the ball's, through
// gnuplot as the other plots.
#pragma once
#include <string>
#include <vector>
#include "host/world/field.hpp"

namespace host {

struct PathPoint {
  double t, robot_x, robot_y, estimate_x, estimate_y, ball_x, ball_y;
};

// Writes `dir`/paths.csv and `dir`/field.png; false with `error` if either fails.
bool write_field_picture(const world::FieldGeometry& field, const std::vector<PathPoint>& path, const std::string& dir,
                         const std::string& title, std::string& error);

// Several robots (a match, match_run.hpp): each one's path in its colour
// (gnuplot's, e.g. '#00b0d0'), `dir`/paths_<name>.csv each, the ball's
// path from the first.
struct RobotPath {
  std::string name, colour;
  std::vector<PathPoint> points;
};
bool write_field_picture(const world::FieldGeometry& field, const std::vector<RobotPath>& paths, const std::string& dir,
                         const std::string& title, std::string& error);

}  // namespace host
