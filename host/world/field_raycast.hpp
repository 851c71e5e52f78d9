// Rays against the field of field.hpp as data, for the simulated camera:
// the carpet z = 0 (green, white within half the line width of a line or of
// the centre circle, the floor beyond it), the ball, the goals (posts,
// crossbar and back wall as boxes, as Field::add_goal builds them) and the
// landmark poles (cylinders of three coloured segments). Colours are
// vision_fw's object codes.
//
// The poles (the 2009 Humanoid League rules as we read them; the thesis
// shows none): three equal segments, the outer two in one goal's colour and
// the middle in the other's; the pole left of the yellow goal seen from the
// centre spot (+y) is yellow-blue-yellow from the bottom, the one at -y
// blue-yellow-blue.
#pragma once
#include <cstdint>
#include <vector>
#include "host/world/camera.hpp"
#include "host/world/field.hpp"

namespace host {
namespace world {

class FieldRaycast {
 public:
  FieldRaycast(const FieldGeometry& geometry, const double ball_centre[3]);
  // Other robots' bodies as oriented boxes, each in its class; a bounding
  // sphere per run of boxes of one `group` (a robot) lets a ray that misses
  // it skip them all.
  void set_boxes(const std::vector<SceneBox>& boxes);
  // The class of the first surface the ray origin + t dir (t > 0) meets; 0
  // (unknown) when it meets none (above the horizon) or the floor beyond
  // the carpet. `distance` gets t (infinity for none).
  uint8_t cast(const double origin[3], const double dir[3], double& distance) const;
  // The carpet's colour at a point of z = 0 (green, white or 0 off the carpet).
  uint8_t carpet_class(double x, double y) const;

 private:
  struct Box {
    double lo[3], hi[3];
    uint8_t object;
  };
  struct Pole {
    double x, y;
    uint8_t segments[3];  // bottom to top
  };
  FieldGeometry g_;
  double ball_[3];
  std::vector<LineSegment> lines_;
  std::vector<Box> boxes_;
  std::vector<Pole> poles_;
  struct Group {
    double centre[3], radius;
    std::size_t first, count;
  };
  std::vector<SceneBox> scene_boxes_;
  std::vector<Group> groups_;
};

}  // namespace world
}  // namespace host
