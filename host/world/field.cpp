#include "field.hpp"

#include <cmath>

namespace host {
namespace world {

std::vector<LineSegment> FieldGeometry::lines() const {
  double hx = length / 2, hy = width / 2, ga = goal_area_width / 2;
  std::vector<LineSegment> l = {
      {-hx, -hy, hx, -hy}, {-hx, hy, hx, hy},  // touch lines
      {-hx, -hy, -hx, hy}, {hx, -hy, hx, hy},  // goal lines
      {0, -hy, 0, hy},                         // centre line
  };
  for (double s : {-1.0, 1.0}) {  // goal areas
    double x = s * hx, xi = s * (hx - goal_area_depth);
    l.push_back({x, -ga, xi, -ga});
    l.push_back({x, ga, xi, ga});
    l.push_back({xi, -ga, xi, ga});
  }
  return l;
}

std::vector<FieldGeometry::Box> FieldGeometry::goal_boxes() const {
  std::vector<Box> boxes;
  for (double s : {1.0, -1.0}) {
    bool yellow = s > 0;
    double x = s * (length / 2 + post_diameter / 2), d = post_diameter, hw = goal_width / 2;
    for (double side : {-1.0, 1.0})
      boxes.push_back(Box{{x, side * (hw + d / 2), goal_height / 2}, {d, d, goal_height}, yellow});
    boxes.push_back(Box{{x, 0, goal_height + d / 2}, {d, goal_width + 2 * d, d}, yellow});
    boxes.push_back(Box{{s * (length / 2 + goal_depth), 0, 0.2}, {0.02, goal_width, 0.4}, yellow});  // the 40 cm wall
  }
  return boxes;
}

Field::Field(Physics& physics, const FieldGeometry& geometry, double ball_x, double ball_y)
    : physics_(physics), geometry_(geometry) {
  physics_.add_ground();
  const FieldGeometry& g = geometry_;
  for (const FieldGeometry::Box& b : g.goal_boxes())  // yellow at +x, blue at -x
    add_static_box(b.centre[0], b.centre[1], b.centre[2], b.size[0], b.size[1], b.size[2]);
  for (double s : {-1.0, 1.0}) {
    dGeomID pole = dCreateCylinder(physics_.space(), g.pole_diameter / 2, g.pole_height);
    dGeomSetPosition(pole, 0, s * (g.width / 2 + g.pole_offset), g.pole_height / 2);
    Physics::classify(pole, kStaticGeoms);
  }
  ball_ = dBodyCreate(physics_.world());
  dMass m;
  dMassSetSphereTotal(&m, g.ball_mass_kg, g.ball_diameter / 2);
  dBodySetMass(ball_, &m);
  dBodySetPosition(ball_, ball_x, ball_y, g.ball_diameter / 2);
  dGeomID sphere = dCreateSphere(physics_.space(), g.ball_diameter / 2);
  dGeomSetBody(sphere, ball_);
  Physics::classify(sphere, kBallGeoms);
}

void Field::add_static_box(double x, double y, double z, double sx, double sy, double sz) {
  dGeomID box = dCreateBox(physics_.space(), sx, sy, sz);
  dGeomSetPosition(box, x, y, z);
  Physics::classify(box, kStaticGeoms);
}

// Two posts, the crossbar and the back wall, behind the goal line at x_sign x 3 m.
void Field::place_ball(double x, double y) {
  dBodySetPosition(ball_, x, y, geometry_.ball_diameter / 2);
  dBodySetLinearVel(ball_, 0, 0, 0);
  dBodySetAngularVel(ball_, 0, 0, 0);
}

void Field::ball_position(double out[3]) const {
  const dReal* p = dBodyGetPosition(ball_);
  for (int i = 0; i < 3; ++i) out[i] = p[i];
}

void Field::ball_velocity(double out[3]) const {
  const dReal* v = dBodyGetLinearVel(ball_);
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

void Field::after_step() {
  // A tennis ball on carpet stops from 1 m/s within about 3 m: a rolling
  // resistance of about 0.02 g, applied as a decay of its spin and speed.
  const double h = physics_.step_size(), k = std::exp(-0.3 * h);
  const dReal* w = dBodyGetAngularVel(ball_);
  dBodySetAngularVel(ball_, w[0] * k, w[1] * k, w[2] * k);
}

}  // namespace world
}  // namespace host
