// One frame of a run as a picture: the field (carpet, lines, goals, poles),
// the ball and the robot's bodies from a scene log frame, seen from a
// viewing camera; in a corner, the robot's own camera image (the simulated
// head camera of host/world/camera.hpp) with vision_fw's regions on it.
#pragma once
#include "host/view/raster.hpp"
#include "host/view/scene_log.hpp"
#include "host/world/camera.hpp"
#include "host/world/field.hpp"
#include "host/world/robot_model.hpp"

namespace host {
namespace view {

struct ViewOptions {
  int width = 960, height = 600;
  ViewCamera camera;
  bool follow_robot = true;  // aim the camera at the trunk (its eye keeps its offset from it)
  bool camera_inset = true;  // the robot's view, top right (2x from 960 px wide)
  world::Lens lens = world::Lens::kPinhole;
};

// The colours, also what a test looks for.
Colour carpet_colour();
Colour line_colour();
Colour ball_colour();
Colour goal_colour(bool yellow);
Colour body_colour(const world::BodySpec& body, int index);
Colour region_box_colour();

// The robot's camera image of the frame (160 x 120) with the regions' boxes.
Image robot_camera_image(const world::RobotModel& model, const SceneFrame& frame, const world::FieldGeometry& field,
                         world::Lens lens, size_t* region_count = nullptr);

Image render_frame(const world::RobotModel& model, const SceneFrame& frame, const world::FieldGeometry& field,
                   const ViewOptions& options);

}  // namespace view
}  // namespace host
