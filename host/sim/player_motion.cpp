#include "player_motion.hpp"

#include <algorithm>

#include <cmath>
#include <stdexcept>
#include <string>

#include "cm5_os/walk/dh.hpp"
#include "host/models/servo_model.hpp"
#include "host/vision/bus_regions.hpp"
#include "host/world/robot_camera.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"

namespace host {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
const char* const kLegBodies[walk::kLegServos] = {"hip_yaw", "hip_roll", "thigh", "knee_link",
                                                  "shank",   "ankle",    "foot"};
// The camera above the carpet while the engine holds its crouch (measured
// on the 2009 robot in ODE: 0.51-0.55 m walking; 0.57 m standing
// straight). The CM5 takes it as a constant.
constexpr double kCameraHeightM = 0.54;
// The head servo turns the head's +x down for a positive angle.
constexpr double kTiltLimit[2] = {0.0, 1.15};
constexpr double kPanLimit = 1.2;        // following the ball
constexpr double kGlancePanLimit = 2.0;  // looking for a landmark (the neck's stops: +-120 deg)
constexpr double kHeadRate = 6.0;        // rad/s the head's goal may move (an RX-28's speed)
// While the ball is known the head glances up at a landmark for kGlanceS
// every kGlancePeriodS: looking down at the ball it sees none, and the
// pose would run on odometry alone.
constexpr double kGlancePeriodS = 3.0, kGlanceS = 0.8;
constexpr double kKeeperScan = 0.8, kKeeperScanS = 4.0;  // rad, s: 78 deg either side, never the own goal behind

// The odometry's calibration, measured as a real robot's would be: walked
// on the simulated robot (robot_sim --controller walk, 12 s each), the
// trunk's speed against the command: vx 0.12 -> 0.151 m/s, 0.2 -> 0.229,
// 0.3 -> 0.315, 0.45 -> 0.44; vyaw 0.3 -> 0.276 rad/s, 0.5 -> 0.461,
// -0.6 (at 0.1 m/s) -> -0.536.
constexpr double kOdometryTurn = 0.9;
double odometry_forward(double vx) {
  if (vx <= 0) return vx;
  return 0.93 * vx + 0.04 * (vx < 0.1 ? vx / 0.1 : 1.0);
}

// The vision module's transactions: a try's first status byte within 1.5
// ms (it answers at once, return delay 0, but may pause for a camera
// line, 1 ms, between bytes: docs/vision_fw.md), and one try a period:
// a request that meets a line read is lost, and the next period asks
// again. At the start, tries for longer than a camera frame (150 ms).
constexpr uint32_t kVisionTimeoutUs = 1500;
constexpr uint8_t kVisionStartRetries = 120;
constexpr std::size_t kRendersKept = 4;  // a frame's render is at most three back (simavr's frames of 300 ms)
constexpr double kVisionPollMs = 10.0;   // read_bus: once a control period (robot_script.cpp)

// The master's timeout and retries for a scope.
class MasterTries {
 public:
  MasterTries(Master& master, uint32_t timeout_us, uint8_t retries)
      : master_(master), timeout_us_(master.timeout_us), retries_(master.retries) {
    master.timeout_us = timeout_us;
    master.retries = retries;
  }
  ~MasterTries() {
    master_.timeout_us = timeout_us_;
    master_.retries = retries_;
  }
  MasterTries(const MasterTries&) = delete;
  MasterTries& operator=(const MasterTries&) = delete;

 private:
  Master& master_;
  uint32_t timeout_us_;
  uint8_t retries_;
};

double clamp(double v, double low, double high) { return v < low ? low : v > high ? high : v; }
double toward(double from, double to, double step) {
  return from + clamp(to - from, -step, step);
}

}  // namespace

PlayerMotion::PlayerMotion(world::Robot& robot, world::Field& field, const walk::WalkParameters<double>& parameters,
                           const PlayerSettings& settings)
    : robot_(robot), field_(field), settings_(settings), engine_(parameters), intrinsics_(world::pinhole_camera()) {
  const world::RobotModel& model = robot.model();
  ids_ = model.servo_ids();
  servos_ = ids_.size();
  const char* sides[2] = {"left_", "right_"};  // walk::Side order
  for (int s = 0; s < 2; ++s) {
    for (const char* part : kLegBodies) {
      int body = model.body_index(std::string(sides[s]) + part);
      if (body < 1)
        throw std::runtime_error("--controller attacker needs legs of 7 servos (fumanoid2009): " + model.name +
                                 " has no " + sides[s] + part);
      watched_.push_back(model.bodies[static_cast<std::size_t>(body)].servo_id);
      goal_index_[s].push_back(body - 1);  // servo_ids() is the bodies after the trunk
    }
    int shoulder = model.body_index(std::string(sides[s]) + "shoulder");
    if (shoulder >= 1) shoulder_index_[s] = shoulder - 1;
  }
  const int neck = model.body_index("neck"), head = model.body_index("head");
  if (neck < 1 || head < 1) throw std::runtime_error("--controller attacker needs a neck and a head: " + model.name);
  pan_index_ = neck - 1;
  tilt_index_ = head - 1;
  watched_.push_back(model.bodies[static_cast<std::size_t>(neck)].servo_id);
  watched_.push_back(model.bodies[static_cast<std::size_t>(head)].servo_id);
  walk_angles_.assign(servos_, 0.0);

  ::world::world_init(world_, settings.player, ::world::Pose2{float(settings.start_x), float(settings.start_y),
                                                 float(settings.start_yaw)});
  world_.game.phase = settings.playing ? ::world::GamePhase::kPlaying : ::world::GamePhase::kInitial;
  world_.game.team = settings.team;
  world_.game.strategy = settings.strategy;
  world_.camera.focal_px = float(intrinsics_.focal_px());
  world_.camera.height_m = float(kCameraHeightM);

  const csbp::WalkInterface walk{this,
                                 &PlayerMotion::set_velocity,
                                 &PlayerMotion::control_cycle,
                                 &PlayerMotion::is_standing,
                                 &PlayerMotion::take_step,
                                 &PlayerMotion::foot_offset};
  const csbp::JointSink sink{this, &PlayerMotion::write_goals};
  uint16_t initial[csbp::kMotionJoints];
  for (uint16_t& g : initial) g = 512;
  csbp::planner_init(planner_, world_, walk, sink, initial, settings.player);
  // The thesis-style keyframe kick topples the ODE robot (docs/playing.md):
  // the walking kick, through the ball for 2.5 s at 0.3 m/s.
  planner_.behaviour.tuning.kick_walk_ms = settings.keyframe_kick ? 0 : 2500;
  planner_.behaviour.tuning.kick_speed = 0.3f;
}

void PlayerMotion::set_velocity(void* self, const csbp::WalkVelocity& v) {
  static_cast<PlayerMotion*>(self)->engine_.set_command({v.vx, v.vy, v.vyaw});
}

// The engine's 10 ms step on this period's reading; its goals, and the
// odometry: the engine's own (ramped) velocity times the stepping gate,
// integrated in the frame of the step's start and reported when the legs
// exchange (the CM5 knows only what it commanded).
void PlayerMotion::control_cycle(void* self, uint16_t dt_ms) {
  PlayerMotion& p = *static_cast<PlayerMotion*>(self);
  if (p.keyframes_played_) {
    // After a static motion (a stand-up) the engine's step is stale: it
    // starts again from standing straight, as at the start of the game.
    p.keyframes_played_ = false;
    p.engine_ = walk::WalkEngine<double>(p.engine_.parameters());
  }
  const RobotReading& last = *p.last_;
  walk::WalkInput<double> in;
  in.dt = dt_ms / 1000.0;
  in.joints_valid = last.positions_answered && last.positions_rad.size() == p.watched_.size();
  if (in.joints_valid)
    for (int s = 0; s < 2; ++s)
      for (uint8_t j = 0; j < walk::kLegServos; ++j) in.joints[s][j] = last.positions_rad[s * walk::kLegServos + j];
  in.joints_age = 2 * RobotScript::kPeriodS;
  in.contacts = last.feet_answered ? last.feet_contact : 0;
  in.imu_valid = last.imu_answered;
  in.trunk_pitch = last.imu_pitch_deg * kDegToRad;
  in.trunk_roll = last.imu_roll_deg * kDegToRad;
  in.pitch_rate = last.imu_pitch_rate_dps * kDegToRad;
  in.roll_rate = last.imu_roll_rate_dps * kDegToRad;
  walk::WalkOutput<double> out;
  p.engine_.step(in, out);
  for (int s = 0; s < 2; ++s)
    for (uint8_t j = 0; j < walk::kLegServos; ++j)
      p.walk_angles_[static_cast<std::size_t>(p.goal_index_[s][j])] = out.joints[s][j];
  for (int s = 0; s < 2; ++s)
    if (p.shoulder_index_[s] >= 0) p.walk_angles_[static_cast<std::size_t>(p.shoulder_index_[s])] = out.shoulder_pitch[s];
  // Where the goals put the feet (the sole frames in the pelvis's, D-H):
  // half the soles' distance across, the width the engine rolls the legs
  // out by as it stands now (the sway's shift moves both feet alike).
  walk::Pose<double> left, right;
  walk::leg_fk_servos(walk::Side::kLeft, out.joints[0], left, p.engine_.parameters().geometry);
  walk::leg_fk_servos(walk::Side::kRight, out.joints[1], right, p.engine_.parameters().geometry);
  p.foot_offset_ = 0.5 * (left.p[1] - right.p[1]);
  // The Motion layer's goals "as last written" are where a static motion
  // starts from: the walk's, in Dynamixel units (slot i is id i + 1).
  for (std::size_t i = 0; i < p.servos_; ++i) {
    const uint8_t slot = static_cast<uint8_t>(p.ids_[i] - 1);
    if (slot < csbp::kMotionJoints && static_cast<int>(i) != p.pan_index_ && static_cast<int>(i) != p.tilt_index_)
      p.planner_.motion.goals[slot] = static_cast<uint16_t>(clamp(std::round(models::angle_to_counts(p.walk_angles_[i])), 0, 1023));
  }

  const walk::WalkState<double>& w = p.engine_.state();
  const double dt = in.dt * w.gate;
  const double c = std::cos(p.odometry_[2]), s = std::sin(p.odometry_[2]);
  const double vx = odometry_forward(w.vx), vyaw = kOdometryTurn * w.vyaw;
  p.odometry_[0] += (vx * c - w.vy * s) * dt;
  p.odometry_[1] += (vx * s + w.vy * c) * dt;
  p.odometry_[2] += vyaw * dt;
  if (w.steps != p.reported_steps_) {
    p.reported_steps_ = w.steps;
    p.step_ = ::world::Odometry{float(p.odometry_[0]), float(p.odometry_[1]), float(p.odometry_[2])};
    p.step_ready_ = true;
    p.odometry_[0] = p.odometry_[1] = p.odometry_[2] = 0;
  }
}

float PlayerMotion::foot_offset(void* self) { return static_cast<float>(static_cast<PlayerMotion*>(self)->foot_offset_); }

bool PlayerMotion::is_standing(void* self) {
  const walk::WalkState<double>& w = static_cast<PlayerMotion*>(self)->engine_.state();
  return w.gate == 0 && w.vx == 0 && w.vy == 0 && w.vyaw == 0;
}

bool PlayerMotion::take_step(void* self, ::world::Odometry& step) {
  PlayerMotion& p = *static_cast<PlayerMotion*>(self);
  if (!p.step_ready_) return false;
  step = p.step_;
  p.step_ready_ = false;
  return true;
}

void PlayerMotion::write_goals(void* self, const uint16_t* goals) {
  PlayerMotion& p = *static_cast<PlayerMotion*>(self);
  for (uint8_t j = 0; j < csbp::kMotionJoints; ++j) p.keyframe_goals_[j] = goals[j];
  p.keyframe_written_ = true;
}

void PlayerMotion::set_vision(std::function<void(const std::vector<uint8_t>&)> show, double frame_s, uint8_t id) {
  show_ = std::move(show);
  vision_frame_s_ = frame_s;
  vision_id_ = id;
}

// The robot's camera where the ODE head is, the ball where the ODE ball
// is, the other robots' bodies; the render before the vision module's
// camera, with where the camera looked (the neck servos' read angles and
// the IMU's pitch: what the CM5 knows) kept for the frame that shows it.
void PlayerMotion::render(uint32_t now_ms) {
  if (!show_) return;
  world::CameraScene scene;
  scene.geometry = field_.geometry();
  field_.ball_position(scene.ball);
  for (std::size_t k = 0; k < others_.size(); ++k) {
    const world::Robot& other = *others_[k].robot;
    for (std::size_t b = 0; b < other.model().bodies.size(); ++b) {
      const world::Pose p = other.body_pose(b);
      const world::Vec3& size = other.model().bodies[b].size;
      world::SceneBox box{{p.position[0], p.position[1], p.position[2]}, {}, {size.x / 2, size.y / 2, size.z / 2},
                          b == 0 ? others_[k].marker : uint8_t(vision_fw::kBlack), static_cast<int>(k)};
      for (int i = 0; i < 9; ++i) box.rotation[i] = p.rotation[i];
      scene.boxes.push_back(box);
    }
  }
  world::CameraNoise noise;
  noise.seed = static_cast<uint32_t>(settings_.seed * 100003u + vision_bus_.renders);
  const world::CameraExposure exposure = world::exposure_of(robot_, field_, settings_.camera_exposure_s);
  const world::CameraFrame frame = world::render_exposed(intrinsics_, world::camera_pose_of(robot_), scene, exposure, noise);
  show_(frame.stream);
  ++vision_bus_.renders;
  const double trunk_pitch = last_ && last_->imu_answered ? last_->imu_pitch_deg * kDegToRad : 0.0;
  renders_.push_back({now_ms, float(read_pan_), float(read_tilt_ + trunk_pitch)});
  if (renders_.size() > kRendersKept) renders_.erase(renders_.begin());
}

// At the start: the module answers at once (return delay 0, as the
// servos): its factory 500 us would cost each of its transactions that.
// Its EEPROM area keeps the setting across resets, but a new (or reset)
// module has the factory value, so the master sets it at every start.
void PlayerMotion::start(Master& master) {
  if (!show_) return;
  MasterTries tries(master, kVisionTimeoutUs, kVisionStartRetries);
  vision_bus_.set_up = master.write_byte(vision_id_, vision_fw::reg::return_delay_time, 0) == dxl::Result::kOk;
}

// One poll of the module a period (frame_counter, result_count,
// late_lines: one READ); when a frame has ended since the last one taken,
// its regions through the window (host/vision/bus_regions), whole or not
// at all. A list that changed meanwhile, or a frame already followed by
// the next one's growing, is not taken (torn); a transaction lost to a
// line read is asked again at the next period.
void PlayerMotion::read_bus(Master& master) {
  if (!show_) return;
  namespace reg = vision_fw::reg;
  MasterTries tries(master, kVisionTimeoutUs, 0);
  ++vision_bus_.polls;
  uint8_t head[3];
  static_assert(reg::result_count == reg::frame_counter + 1 && reg::late_lines == reg::frame_counter + 2, "one read");
  if (master.read(vision_id_, reg::frame_counter, 3, head) != dxl::Result::kOk) {
    ++vision_bus_.unanswered;
    return;
  }
  vision_bus_.late_lines = head[2];
  const bool growing = head[1] == vision_fw::kGrowing;
  if (counter_known_ && head[0] == counter_) {  // no new frame: one under way, or none yet
    if (!growing) last_idle_ms_ = now_ms_, growing_seen_ = false;
    else if (!growing_seen_) growing_seen_ = true, first_growing_ms_ = now_ms_;
    return;
  }
  if (growing) {  // it ended, and the next one began: its list is gone
    counter_known_ = true;
    counter_ = head[0];
    growing_seen_ = false;
    ++vision_bus_.torn;
    return;
  }
  const vision::BusRegions got = vision::read_bus_regions(master, vision_id_);
  if (got.result != dxl::Result::kOk) {
    ++vision_bus_.unanswered;
    return;
  }
  counter_known_ = true;
  counter_ = got.frame;
  if (got.torn) {
    ++vision_bus_.torn;
    return;
  }
  regions_ = got.regions;
  regions_ready_ = true;
  // The render the frame showed: the one latched at its start (the
  // camera's VSYNC), between the last poll that found no frame under way
  // and the first that found it growing (simavr's camera, whose frames are
  // whole under the robot's traffic since the module's receive interrupt
  // follows others' headers: docs/vision_fw.md; when a frame's lines
  // spanned two of the camera's, the middle of its reading was taken); else
  // (the host build, whose frames take no time) a frame's time before now:
  // the last render.
  // The blanking's polls are answered (the module waits for VSYNC with
  // interrupts on), so the latch came within a poll of the last idle one;
  // a line read may hide the first polls of the frame.
  const double latch_by = std::min(double(first_growing_ms_), double(last_idle_ms_) + kVisionPollMs);
  frame_started_before_ms_ =
      growing_seen_ ? (double(last_idle_ms_) + latch_by) / 2 : double(now_ms_) - vision_frame_s_ * 1000.0;
  growing_seen_ = false;
  last_idle_ms_ = now_ms_;
}

// One frame of the vision module (thesis 10.2.1's region growing on the
// module, 4.2.1's post-processing on the main controller): the regions
// read at the last period into the world model, with the camera's angles
// of the render that frame showed (read_bus: the last one before the
// middle of the frame's reading). A frame from before the first render
// (the camera's black) is not used.
void PlayerMotion::see(uint32_t now_ms) {
  regions_ready_ = false;
  const Render* shown = nullptr;
  for (const Render& r : renders_)
    if (double(r.ms) <= frame_started_before_ms_) shown = &r;
  if (shown == nullptr) return;
  world_.camera.pan = shown->pan;
  world_.camera.pitch_down = shown->pitch_down;
  ::world::world_on_regions(world_, regions_.data(), static_cast<uint8_t>(regions_.size()), now_ms);
  ++frames_;
  if (world_.last_percept.ball.seen) ++frames_with_ball_;
}

// The head follows the ball the world model knows: pan to its bearing,
// tilt to put its centre in the image's middle row. Without one it nods
// between a far view (0.35 rad down: 0.6 m to the horizon) and a near one
// (0.85 rad: 0.25 m to 1.7 m) every half second.
void PlayerMotion::move_head(double t) {
  double pan = 0, tilt = 0;
  const double glance_phase = std::fmod(t, kGlancePeriodS);
  if (world_.ball.known && glance_phase > kGlancePeriodS - kGlanceS) {
    // A glance at the landmarks for the pose: the goal it plays towards if
    // the neck can turn to it, else the nearer pole.
    const ::world::Pose2& pose = world_.pose.mean;
    double best = 10;
    const uint8_t ahead = world_.game.team == 0 ? ::world::kYellowGoal : ::world::kBlueGoal;
    const uint8_t behind = world_.game.team == 0 ? ::world::kBlueGoal : ::world::kYellowGoal;
    for (uint8_t l : {ahead, uint8_t(::world::kPoleYby), uint8_t(::world::kPoleByb), behind}) {
      const ::world::Point2 at = ::world::to_robot_frame(pose, ::world::landmark_position(l));
      const double bearing = std::atan2(at.y, at.x);
      if (std::fabs(bearing) < kGlancePanLimit && std::fabs(bearing) < best) {
        best = std::fabs(bearing);
        pan = bearing;
      }
      if (best < kPanLimit && l == ahead) break;
    }
    pan = clamp(pan, -kGlancePanLimit, kGlancePanLimit);
    tilt = 0.12;
  } else if (world_.ball.known) {
    const ::world::Point2 b = world_.ball.relative;
    pan = clamp(std::atan2(b.y, b.x), -kPanLimit, kPanLimit);
    tilt = std::atan2(kCameraHeightM - 0.0325, std::hypot(b.x, b.y));
  } else {
    tilt = std::fmod(t, 1.0) < 0.5 ? 0.35 : 0.85;
    // The goalkeeper does not turn to search (its role blocks from the
    // goal): its head sweeps +-kKeeperScan, a triangle of kKeeperScanS,
    // while the field players' looks ahead as their SearchBall turns them.
    if (settings_.player == 1) {
      const double u = std::fmod(t, kKeeperScanS) / kKeeperScanS;
      pan = kKeeperScan * (u < 0.5 ? 4 * u - 1 : 3 - 4 * u);
    }
  }
  tilt = clamp(tilt, kTiltLimit[0], kTiltLimit[1]);
  head_pan_ = toward(head_pan_, pan, kHeadRate * RobotScript::kPeriodS);
  head_tilt_ = toward(head_tilt_, tilt, kHeadRate * RobotScript::kPeriodS);
}

void PlayerMotion::goals(double t, const RobotReading& last, std::vector<double>& angles) {
  const uint32_t now_ms = static_cast<uint32_t>(std::lround(t * 1000.0));
  last_ = &last;
  if (last.positions_answered && last.positions_rad.size() == watched_.size()) {
    read_pan_ = last.positions_rad[2 * walk::kLegServos];
    read_tilt_ = last.positions_rad[2 * walk::kLegServos + 1];
  }
  if (last.imu_answered)
    ::world::world_on_attitude(world_, float(last.imu_pitch_deg * kDegToRad), float(last.imu_roll_deg * kDegToRad));
  now_ms_ = now_ms;
  if (regions_ready_) see(now_ms);
  if (now_ms % settings_.frame_period_ms == 0) render(now_ms);
  ::world::world_tick(world_, now_ms);
  keyframe_written_ = false;
  csbp::planner_step(planner_, now_ms);
  move_head(t);

  angles = walk_angles_;
  if (keyframe_written_) {
    ++keyframe_cycles_;
    keyframes_played_ = true;
    for (std::size_t i = 0; i < servos_; ++i) {
      const uint8_t slot = static_cast<uint8_t>(ids_[i] - 1);
      if (slot < csbp::kMotionJoints && keyframe_goals_[slot] != csbp::kKeepJoint)
        angles[i] = models::counts_to_angle(keyframe_goals_[slot]);
    }
  }
  angles[static_cast<std::size_t>(pan_index_)] = head_pan_;
  angles[static_cast<std::size_t>(tilt_index_)] = head_tilt_;
}

}  // namespace host
