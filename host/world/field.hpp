// The kid-size field of the thesis's years (RoboCup Humanoid League rules
// 2009): 6 x 4 m inside the lines on green carpet, 5 cm white lines, a
// yellow and a blue goal (1.5 m wide, crossbar at 0.9 m, 0.5 m deep), a
// landmark pole at each end of the centre line, the orange tennis ball.
// The geometry is data (the simulated camera draws it); the goals, poles
// and ball are also ODE bodies and geoms the robot can touch.
//
// Frame: origin at the centre spot, x towards the yellow goal, z up.
#pragma once
#include <ode/ode.h>
#include <vector>
#include "host/world/physics.hpp"

namespace host {
namespace world {

enum class FieldColour { kGreen, kWhite, kYellow, kBlue, kOrange };

struct LineSegment {  // a white line's centre line, on z = 0
  double x0, y0, x1, y1;
};

struct FieldGeometry {
  double length = 6.0, width = 4.0;  // inside the outer lines
  double carpet_margin = 0.7;        // green beyond the lines
  double line_width = 0.05;
  double centre_circle_diameter = 1.2;
  double goal_area_depth = 0.6, goal_area_width = 2.2;
  double goal_width = 1.5, goal_height = 0.9, goal_depth = 0.5, post_diameter = 0.1;
  double pole_diameter = 0.2, pole_height = 0.6, pole_offset = 0.3;  // beyond the touch line
  double ball_diameter = 0.065, ball_mass_kg = 0.057;
  std::vector<LineSegment> lines() const;  // straight lines; the circle is centre_circle_diameter
  // The goals' solid parts (posts, crossbar, the 40 cm back wall) as boxes:
  // the ODE field, the camera's rays and the viewer all take them from here.
  struct Box {
    double centre[3], size[3];
    bool yellow;  // the yellow goal (+x), else the blue one
  };
  std::vector<Box> goal_boxes() const;
};

class Field {
 public:
  // Adds the carpet (the ground), the goals and poles, and the ball at (ball_x, ball_y).
  Field(Physics& physics, const FieldGeometry& geometry = {}, double ball_x = 0.5, double ball_y = 0.0);

  const FieldGeometry& geometry() const { return geometry_; }
  void ball_position(double out[3]) const;
  void ball_velocity(double out[3]) const;  // m/s, world
  // Puts the ball at rest on the carpet at (x, y).
  void place_ball(double x, double y);
  // Rolling resistance of the ball on carpet: ODE has none, so each step
  // slows its spin (called by the world after each step).
  void after_step();

 private:
  void add_static_box(double x, double y, double z, double sx, double sy, double sz);

  Physics& physics_;
  FieldGeometry geometry_;
  dBodyID ball_;
};

}  // namespace world
}  // namespace host
