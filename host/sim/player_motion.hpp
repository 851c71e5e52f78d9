// robot_sim --controller attacker: cm5_os's planner as the robot's brain
// (docs/playing.md). Each 10 ms control period, as the CM5 would:
//   - the IMU board's pitch and roll into the world model's posture;
//   - at the vision rate, the robot's camera rendered from its ODE head
//     (host/world/robot_camera) and shown to the robot's vision module on
//     its bus (vision_fw, id 200: host/sim/robot_rig.hpp's show_camera);
//   - after the period's reads, the module's frame_counter polled (one
//     try: the module is deaf while it reads a camera line); when it
//     moved, the frame's regions read through the results window
//     (host/vision/bus_regions), and at the next period they go into
//     cm5_os/world's blob post-processing and the pose EKF, with the head's
//     angles of the render the module's frame showed;
//   - planner_step: the four CSBP layers (thesis 4.2.3), the Strategy making
//     this player the Attacker; the Motion layer drives the real walking
//     engine (cm5_os/walk) through its WalkInterface, whose steps go back to
//     the world model as odometry, and plays keyframes through its JointSink;
//   - the head: the neck's pan and tilt follow the ball the world model
//     knows, and nod between a near and a far view while it knows none.
// Every goal goes out in the master's SYNC_WRITE (robot_script.hpp).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>
#include "cm5_os/csbp/planner.hpp"
#include "cm5_os/walk/walk_engine.hpp"
#include "host/sim/robot_script.hpp"
#include "host/world/camera.hpp"
#include "host/world/field.hpp"
#include "host/world/robot.hpp"
#include "vision_fw/regions.hpp"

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

  // The robot's vision module: `show` puts a render before its camera
  // (RobotRig::show_camera), `frame_s` is from a frame's start on its camera
  // to its results (RobotRig::vision_frame_s), `id` its bus ID. Without
  // one the player sees nothing.
  void set_vision(std::function<void(const std::vector<uint8_t>&)> show, double frame_s, uint8_t id = 200);

  const std::vector<uint8_t>& watched_servos() const override { return watched_; }
  void goals(double t, const RobotReading& last, std::vector<double>& angles) override;
  void start(Master& master) override;
  void read_bus(Master& master) override;

  const ::world::WorldModel& world_model() const { return world_; }
  ::world::WorldModel& world_model() { return world_; }  // the team station's (game phase, mates)
  const csbp::Planner& planner() const { return planner_; }
  const walk::WalkState<double>& walk_state() const { return engine_.state(); }
  uint32_t frames() const { return frames_; }  // the module's frames read over the bus and seen
  uint32_t frames_with_ball() const { return frames_with_ball_; }
  // The vision module's figures on the bus: renders shown to it, polls it
  // did not answer (a camera line read), frames whose list changed while
  // read (torn) or did not come whole, its late_lines register last read.
  struct VisionBusStats {
    uint32_t renders = 0, polls = 0, unanswered = 0, torn = 0, late_lines = 0;
    bool set_up = false;  // its return delay set to 0 at the start
  };
  const VisionBusStats& vision_bus() const { return vision_bus_; }
  uint32_t keyframe_cycles() const { return keyframe_cycles_; }

 private:
  static void set_velocity(void* self, const csbp::WalkVelocity& v);
  static void control_cycle(void* self, uint16_t dt_ms);
  static bool is_standing(void* self);
  static bool take_step(void* self, ::world::Odometry& step);
  static void write_goals(void* self, const uint16_t* goals);
  static float foot_offset(void* self);

  void render(uint32_t now_ms);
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
  double foot_offset_ = csbp::kHipHalfWidth;  // the soles of the engine's last goals: each from the centre line
  uint32_t reported_steps_ = 0;
  bool step_ready_ = false;
  ::world::Odometry step_{};
  double head_pan_ = 0, head_tilt_ = 0.5;     // commanded, rad (tilt + is down)
  double read_pan_ = 0, read_tilt_ = 0.5;     // the neck servos' present positions
  uint32_t frames_ = 0, frames_with_ball_ = 0, keyframe_cycles_ = 0;

  // The vision module on the bus.
  std::function<void(const std::vector<uint8_t>&)> show_;
  double vision_frame_s_ = 0;
  uint8_t vision_id_ = 200;
  struct Render {
    uint32_t ms;
    float pan, pitch_down;  // where the camera looked, as the CM5 knows it
  };
  std::vector<Render> renders_;  // the last few, oldest first
  bool counter_known_ = false;
  uint8_t counter_ = 0;          // the module's frame_counter last taken
  bool regions_ready_ = false;   // read this period, seen at the next
  uint32_t last_idle_ms_ = 0;    // the last poll that found no frame under way
  bool growing_seen_ = false;    // a poll found the next frame under way
  uint32_t first_growing_ms_ = 0;  // the first poll that found it so
  double frame_started_before_ms_ = 0;  // the frame read showed the last render before
  uint32_t now_ms_ = 0;          // this period's
  std::vector<vision_fw::RegionResult> regions_;
  VisionBusStats vision_bus_;
};

}  // namespace host
