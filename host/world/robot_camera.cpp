#include "robot_camera.hpp"

namespace host {
namespace world {

Vec3 camera_offset_in_head(const RobotModel& model) {
  const Vec3& c = model.camera;
  const Vec3& h = model.bodies[static_cast<size_t>(model.head)].centre;
  return Vec3{c.x - h.x, c.y - h.y, c.z - h.z};
}

CameraPose camera_pose_of(const Pose& head, const Vec3& offset) {
  CameraPose pose;
  const double* r = head.rotation;
  const double o[3] = {offset.x, offset.y, offset.z};
  for (int row = 0; row < 3; ++row)
    pose.position[row] = head.position[row] + r[3 * row] * o[0] + r[3 * row + 1] * o[1] + r[3 * row + 2] * o[2];
  for (int i = 0; i < 9; ++i) pose.rotation[i] = r[i];
  return pose;
}

CameraPose camera_pose_of(const Robot& robot) {
  const RobotModel& model = robot.model();
  return camera_pose_of(robot.body_pose(static_cast<size_t>(model.head)), camera_offset_in_head(model));
}

CameraVelocity camera_velocity_of(const Robot& robot) {
  CameraVelocity velocity;
  const CameraPose pose = camera_pose_of(robot);
  robot.body_velocity(static_cast<size_t>(robot.model().head), pose.position, velocity.linear, velocity.angular);
  return velocity;
}

CameraExposure exposure_of(const Robot& robot, const Field& field, double time_s) {
  CameraExposure exposure;
  exposure.time_s = time_s;
  exposure.camera = camera_velocity_of(robot);
  field.ball_velocity(exposure.ball_velocity);
  return exposure;
}

}  // namespace world
}  // namespace host
