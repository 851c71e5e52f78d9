// The scene log: every body of the robot and the ball, a row per frame, so
// a run can be watched again in 3D (tools/robot_view). robot_sim --scene
// FILE writes it; the viewer reads it back and needs nothing else but the
// robot's model (the boxes' sizes) and the field's geometry.
//
//   # fumanoid scene log 1
//   # robot fumanoid2009
//   time_s,ball_x,ball_y,ball_z,trunk_x,trunk_y,trunk_z,trunk_qw,trunk_qx,trunk_qy,trunk_qz,...
//   0.020,0.5,0,0.0325,0.0012,...
//
// Positions in m (world), orientations as unit quaternions (world from
// body), one group of 7 columns a body of the model, in the model's order.
#pragma once
#include <cstdio>
#include <string>
#include <vector>
#include "host/world/robot.hpp"
#include "host/world/robot_model.hpp"

namespace host {
namespace view {

// A body's pose as the log keeps it.
struct BodyPose {
  double position[3] = {0, 0, 0};
  double q[4] = {1, 0, 0, 0};  // w, x, y, z
};

struct SceneFrame {
  double t = 0;
  double ball[3] = {0, 0, 0};
  std::vector<BodyPose> bodies;  // one a body of the model, in its order
};

BodyPose body_pose_of(const world::Pose& pose);
// The row-major rotation (world from body) of a unit quaternion.
void rotation_of(const double q[4], double r[9]);

class SceneLogWriter {
 public:
  SceneLogWriter() = default;
  ~SceneLogWriter();
  SceneLogWriter(const SceneLogWriter&) = delete;
  SceneLogWriter& operator=(const SceneLogWriter&) = delete;

  // False, with the reason in `error`, when the file cannot be written.
  bool open(const std::string& path, const world::RobotModel& model, std::string& error);
  bool is_open() const { return file_ != nullptr; }
  // One frame: the robot's bodies now and the ball's centre.
  void write(double t, const world::Robot& robot, const double ball[3]);
  void close();

 private:
  std::FILE* file_ = nullptr;
};

struct SceneLog {
  std::string robot;  // the model's name
  std::vector<std::string> bodies;
  std::vector<SceneFrame> frames;
};

// Reads a whole scene log; false, with the file, line and reason in
// `error`, for anything that is not one (a bad number, a short row, a body
// count that does not match its header, times that go backwards).
bool read_scene_log(const std::string& path, SceneLog& out, std::string& error);
// The frame at time t: the last one at or before it (the first before them all).
const SceneFrame* frame_at(const SceneLog& log, double t);

}  // namespace view
}  // namespace host
