// robot_sim --controller attacker: cm5_os's planner as the robot's brain
// (docs/playing.md). Each 10 ms control period, as the CM5 would:
//   - the IMU board's pitch and roll into the world model's posture;
//   - at the vision rate, the robot's camera rendered from its ODE head
//     (host/world/robot_camera), vision_fw's region growing through the
//     built-in LUT (host/vision/frame_regions), the regions into
//     cm5_os/world's blob post-processing and the pose EKF;
//   - planner_step: the four CSBP layers (thesis 4.2.3), the Strategy making
//     this player the Attacker; the Motion layer drives the real walking
//     engine (cm5_os/walk) through its WalkInterface, whose steps go back to
//     the world model as odometry, and plays keyframes through its JointSink;
//   - the head: the neck's pan and tilt follow the ball the world model
//     knows, and nod between a near and a far view while it knows none.
// Every goal goes out in the master's SYNC_WRITE (robot_script.hpp).
#pragma once
#include <cstdint>
#include <vector>
#include "cm5_os/csbp/planner.hpp"
#include "cm5_os/walk/walk_engine.hpp"
#include "host/sim/robot_script.hpp"
#include "host/world/camera.hpp"
#include "host/world/field.hpp"
#include "host/world/robot.hpp"

namespace host {

struct PlayerSettings {
  uint32_t frame_period_ms = 100;  // the vision rate: 10 frames a second
  uint64_t seed = 1;               // the camera's noise
  double camera_exposure_s = 0.0;  // its motion blur (camera_blur.hpp); 0: none
  double start_x = 0, start_y = 0, start_yaw = 0;  // the kick-off pose the world model starts from
  bool keyframe_kick = false;      // the keyframe kick of motions.cpp instead of the walking kick
  // Who it is (a match, match_run.hpp): team 0 plays towards the yellow
  // goal, 1 towards the blue; player 1 is the GoalKeeper (strategy_layer.cpp),
  // 2 and 3 field players as the strategy arranges them.
  uint8_t team = 0, player = 3;
  uint8_t strategy = csbp::kStrategyOffensive;  // player 3 attacks (alone: no mate to defend)
  bool playing = true;  // false: the game's phase is initial until a game server starts it
};

class PlayerMotion : public Motion {
 public:
  // Throws std::runtime_error when the model has no 7-servo legs or no neck.
  PlayerMotion(world::Robot& robot, world::Field& field, const walk::WalkParameters<double>& parameters,
               const PlayerSettings& settings);
  PlayerMotion(const PlayerMotion&) = delete;
  PlayerMotion& operator=(const PlayerMotion&) = delete;

  // The other robots on the field (a match): the camera sees their bodies,
  // black, the trunk in its team's marker colour (vision_fw::kCyan or
  // kMagenta, thesis table 10.2).
  struct Other {
    const world::Robot* robot;
    uint8_t marker;
  };
  void set_others(const std::vector<Other>& others) { others_ = others; }

  const std::vector<uint8_t>& watched_servos() const override { return watched_; }
  void goals(double t, const RobotReading& last, std::vector<double>& angles) override;

  const ::world::WorldModel& world_model() const { return world_; }
  ::world::WorldModel& world_model() { return world_; }  // the team station's (game phase, mates)
  const csbp::Planner& planner() const { return planner_; }
  const walk::WalkState<double>& walk_state() const { return engine_.state(); }
  uint32_t frames() const { return frames_; }
  uint32_t frames_with_ball() const { return frames_with_ball_; }
  uint32_t keyframe_cycles() const { return keyframe_cycles_; }

 private:
  static void set_velocity(void* self, const csbp::WalkVelocity& v);
  static void control_cycle(void* self, uint16_t dt_ms);
  static bool is_standing(void* self);
  static bool take_step(void* self, ::world::Odometry& step);
  static void write_goals(void* self, const uint16_t* goals);

  void see(uint32_t now_ms);
  void move_head(double t);

  world::Robot& robot_;
  world::Field& field_;
  std::vector<Other> others_;
  PlayerSettings settings_;
  walk::WalkEngine<double> engine_;
  ::world::WorldModel world_;
  csbp::Planner planner_;
  world::CameraIntrinsics intrinsics_;

  std::vector<uint8_t> watched_;    // left leg's 7, the right's, neck pan, head tilt
  std::vector<int> goal_index_[2];  // [side][servo] -> index in servo_ids()
  int shoulder_index_[2] = {-1, -1};
  int pan_index_ = -1, tilt_index_ = -1;
  std::vector<uint8_t> ids_;        // servo_ids()
  std::size_t servos_ = 0;

  const RobotReading* last_ = nullptr;  // this period's input to the engine
  std::vector<double> walk_angles_;     // the engine's last goals, servo_ids() order
  uint16_t keyframe_goals_[csbp::kMotionJoints] = {};
  bool keyframe_written_ = false;       // this period
  bool keyframes_played_ = false;       // since the walking engine last ran: it starts afresh
  double odometry_[3] = {0, 0, 0};      // since the last step report, robot frame at its start
  uint32_t reported_steps_ = 0;
  bool step_ready_ = false;
  ::world::Odometry step_{};
  double head_pan_ = 0, head_tilt_ = 0.5;     // commanded, rad (tilt + is down)
  double read_pan_ = 0, read_tilt_ = 0.5;     // the neck servos' present positions
  uint32_t frames_ = 0, frames_with_ball_ = 0, keyframe_cycles_ = 0;
};

}  // namespace host
