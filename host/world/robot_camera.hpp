// Where a robot's camera is: the head body's pose (Robot::body_pose) and
// the camera point of its model (RobotModel::camera, given in the standing
// pose), the optical axis along the head's +x. robot_sim renders the
// robot's view from this (camera.hpp).
#pragma once
#include "host/world/camera.hpp"
#include "host/world/camera_blur.hpp"
#include "host/world/field.hpp"
#include "host/world/robot.hpp"

namespace host {
namespace world {

// The camera offset in the head body's frame: the standing pose has every
// body unrotated in model coordinates, so it is camera - head centre.
Vec3 camera_offset_in_head(const RobotModel& model);
CameraPose camera_pose_of(const Pose& head, const Vec3& offset_in_head);
CameraPose camera_pose_of(const Robot& robot);
// How the camera moves now: the head body's velocity at the camera point
// and its angular velocity (ODE's).
CameraVelocity camera_velocity_of(const Robot& robot);
// An exposure of `time_s` ending now (camera_blur.hpp): the camera's and
// the ball's velocities from ODE.
CameraExposure exposure_of(const Robot& robot, const Field& field, double time_s);

}  // namespace world
}  // namespace host
