// The robot's scripted master, until cm5_os takes the bus: what `make sim`
// runs on the field. It commands the joints only with Dynamixel packets,
// one SYNC_WRITE of every goal position a control period (10 ms), and reads
// the IMU board's pitch and roll and the feet board's contacts the same way.
//
// Postures (per leg: squat and lift, both legs: lean and sideways shift) are
// turned into joint angles by the robot's own joint layout (the thesis's
// pseudo inverse kinematics in its simplest form, chapter 6.2):
//   squat a:  hip pitch -a, knee(s) +2a in all, ankle pitch -a (foot flat, trunk upright)
//   lean d:   ankle pitch -d (the whole robot leans forward about its ankles)
//   shift b:  hip roll -b, ankle roll +b (legs parallel, trunk upright, the hips move left)
// Sequences:
//   stand      torque on, every joint at 0
//   limp       torque never enabled (the robot falls)
//   scripted   stand, squat 25 deg, lean 8 deg, shift onto the left foot,
//              lift the right one 25 deg, back, stand (18 s, then standing)
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>
#include "host/bus/bus_master.hpp"
#include "host/world/robot_model.hpp"

namespace host {

struct Posture {
  double squat_deg[2] = {0, 0};  // left, right
  double lean_deg = 0;
  double shift_deg = 0;  // + moves the hips over the left foot
};

enum class Sequence { kStand, kLimp, kScripted };
bool parse_sequence(const std::string& name, Sequence& out);

// The posture of a sequence at time t (interpolated between its keyframes).
Posture posture_at(Sequence sequence, double t);
// Joint angles (rad) of a posture, one per servo of `model` in servo_ids() order.
std::vector<double> joint_angles(const world::RobotModel& model, const Posture& posture);

struct RobotReading {
  bool imu_answered = false;
  double imu_pitch_deg = 0, imu_roll_deg = 0;
  double imu_pitch_rate_dps = 0, imu_roll_rate_dps = 0;  // the gyros less their bias
  bool feet_answered = false;
  uint8_t feet_contact = 0;
  // Present positions (rad) of the Motion's watched servos, in its order.
  bool positions_answered = false;
  std::vector<double> positions_rad;
};

// A source of goals in place of a sequence's postures (the walking engine,
// walk_motion.hpp): asked once a control period, with the last period's
// reading, for every servo's goal in servo_ids() order.
class Motion {
 public:
  virtual ~Motion() = default;
  virtual const std::vector<uint8_t>& watched_servos() const = 0;  // read back each period
  virtual void goals(double t, const RobotReading& last, std::vector<double>& angles) = 0;
  // A Motion's own devices (PlayerMotion's vision module): start() once
  // every servo and board answered, read_bus() each period after the
  // script's reads. Their failures are the Motion's to count, not the
  // script's (the vision module is deaf while it reads a camera line).
  virtual void start(Master& /*master*/) {}
  virtual void read_bus(Master& /*master*/) {}
};

class RobotScript {
 public:
  static constexpr double kPeriodS = 0.01;

  RobotScript(Scheduler& scheduler, Master& master, const world::RobotModel& model, Sequence sequence);
  RobotScript(Scheduler& scheduler, Master& master, const world::RobotModel& model, Motion& motion);

  // Waits until every device answers a PING (at most 0.5 s), then runs
  // until `end_s` of simulated time from then; calls `sample` once a
  // period, after that period's packets.
  void run(double end_s, const std::function<void(double t, const RobotReading&)>& sample);
  // run() in pieces: begin() waits for the devices; each period() is one
  // control period (its packets, then `sample`), false once the run is
  // over (past end_s, or stopped).
  void begin(double end_s);
  bool period(const std::function<void(double t, const RobotReading&)>& sample);
  // Waits for the periods through `clock` (several masters on one
  // scheduler, host/sim/turns.hpp); its port must wait through it too.
  void set_clock(MasterClock* clock) { clock_ = clock; }
  // Ends run() after the period in which it is called (from `sample`).
  void stop() { stop_ = true; }
  uint64_t failed_transactions() const { return failed_; }
  const std::vector<uint16_t>& last_goals() const { return goals_; }

 private:
  void wait_for_devices();
  void run_until(Time t);

  Scheduler& scheduler_;
  MasterClock* clock_ = nullptr;
  Master& master_;
  const world::RobotModel& model_;
  Sequence sequence_;
  Motion* motion_ = nullptr;
  std::vector<uint8_t> ids_;
  std::vector<uint16_t> goals_;
  uint64_t failed_ = 0;
  bool stop_ = false;
  Time start_ = 0;
  double end_s_ = 0;
  long period_ = 0;
  bool torque_sent_ = false;
  RobotReading last_;
  std::vector<double> angles_;
};

}  // namespace host
