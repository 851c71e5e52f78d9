#include "robot_script.hpp"

#include <cmath>
#include "host/models/servo_model.hpp"

namespace host {

namespace {
constexpr uint8_t kTorqueEnable = 24, kGoalPosition = 30, kPresentPosition = 36;  // servo_fw/control_table.def
constexpr uint8_t kFootContact = 26, kPitch = 44;          // io_fw/control_table.def
constexpr double kRad = 3.14159265358979323846 / 180.0;
Time to_time(double s) { return static_cast<Time>(std::llround(s * 1e12)); }

struct Keyframe {
  double t;
  Posture p;
};

Posture mix(const Posture& a, const Posture& b, double u) {
  // Smooth in and out (no step in the velocity at a keyframe).
  double s = u * u * (3.0 - 2.0 * u);
  Posture m;
  for (int i = 0; i < 2; ++i) m.squat_deg[i] = a.squat_deg[i] + s * (b.squat_deg[i] - a.squat_deg[i]);
  m.lean_deg = a.lean_deg + s * (b.lean_deg - a.lean_deg);
  m.shift_deg = a.shift_deg + s * (b.shift_deg - a.shift_deg);
  return m;
}

std::vector<Keyframe> scripted() {
  Posture stand, squat, lean, shift, lift;
  squat.squat_deg[0] = squat.squat_deg[1] = 25;
  lean.lean_deg = 8;
  shift.shift_deg = 15;
  lift = shift;
  lift.squat_deg[1] = 25;  // the right leg bends: its foot leaves the ground
  return {{0.0, stand},  {1.0, stand},  {2.5, squat}, {4.0, squat}, {5.5, stand},  {6.5, lean},
          {8.0, lean},   {9.0, stand},  {10.5, shift}, {11.5, shift}, {12.5, lift}, {15.5, lift},
          {16.5, shift}, {17.5, stand}};
}

int find(const world::RobotModel& m, const std::string& side, const char* part) {
  return m.body_index(side + "_" + part);
}
}  // namespace

bool parse_sequence(const std::string& name, Sequence& out) {
  if (name == "stand") out = Sequence::kStand;
  else if (name == "limp") out = Sequence::kLimp;
  else if (name == "scripted") out = Sequence::kScripted;
  else return false;
  return true;
}

Posture posture_at(Sequence sequence, double t) {
  if (sequence != Sequence::kScripted) return Posture{};
  static const std::vector<Keyframe> frames = scripted();
  if (t <= frames.front().t) return frames.front().p;
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (t < frames[i].t) return mix(frames[i - 1].p, frames[i].p, (t - frames[i - 1].t) / (frames[i].t - frames[i - 1].t));
  return frames.back().p;
}

std::vector<double> joint_angles(const world::RobotModel& m, const Posture& p) {
  std::vector<double> by_body(m.bodies.size(), 0.0);
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    std::string side = sides[s];
    double a = p.squat_deg[s] * kRad;
    by_body[static_cast<std::size_t>(find(m, side, "thigh"))] = -a;
    int knee_link = find(m, side, "knee_link");
    if (knee_link >= 0) {  // the double knee shares the bend
      by_body[static_cast<std::size_t>(knee_link)] = a;
      by_body[static_cast<std::size_t>(find(m, side, "shank"))] = a;
    } else {
      by_body[static_cast<std::size_t>(find(m, side, "shank"))] = 2 * a;
    }
    by_body[static_cast<std::size_t>(find(m, side, "ankle"))] = -a - p.lean_deg * kRad;
    by_body[static_cast<std::size_t>(find(m, side, "hip_roll"))] = -p.shift_deg * kRad;
    by_body[static_cast<std::size_t>(find(m, side, "foot"))] = p.shift_deg * kRad;
  }
  return std::vector<double>(by_body.begin() + 1, by_body.end());
}

RobotScript::RobotScript(Scheduler& scheduler, Master& master, const world::RobotModel& model, Sequence sequence)
    : scheduler_(scheduler), master_(master), model_(model), sequence_(sequence), ids_(model.servo_ids()) {}

RobotScript::RobotScript(Scheduler& scheduler, Master& master, const world::RobotModel& model, Motion& motion)
    : scheduler_(scheduler), master_(master), model_(model), sequence_(Sequence::kStand), motion_(&motion),
      ids_(model.servo_ids()) {}

// A master's start-up, as a CM-5's: every device answers a PING before the
// first command (a real AVR needs a few milliseconds from power-on to its
// first answer; a WRITE before that is lost).
void RobotScript::wait_for_devices() {
  std::vector<uint8_t> all = ids_;
  all.push_back(model_.imu_board_id);
  all.push_back(model_.feet_board_id);
  Time give_up = scheduler_.now() + to_time(0.5);
  for (uint8_t id : all) {
    while (master_.ping(id) != dxl::Result::kOk) {
      if (scheduler_.now() >= give_up) {
        ++failed_;
        break;
      }
      run_until(scheduler_.now() + to_time(0.001));
    }
  }
}

void RobotScript::run_until(Time t) {
  if (clock_ == nullptr) scheduler_.run_until(t);
  else if (t > scheduler_.now()) clock_->wait(t, [] { return false; });
}

void RobotScript::run(double end_s, const std::function<void(double, const RobotReading&)>& sample) {
  begin(end_s);
  while (period(sample)) {
  }
}

void RobotScript::begin(double end_s) {
  wait_for_devices();
  if (motion_) motion_->start(master_);
  start_ = scheduler_.now();
  end_s_ = end_s;
  period_ = 0;
  torque_sent_ = false;
  goals_.assign(ids_.size(), 512);
  last_ = RobotReading{};
}

bool RobotScript::period(const std::function<void(double, const RobotReading&)>& sample) {
  double t = period_ * kPeriodS;
  if (t > end_s_ || stop_) return false;
  ++period_;
  // Past the period's start already (the last period's packets took
  // longer than 10 ms): this one's follow at once.
  run_until(start_ + to_time(t));
  if (motion_) motion_->goals(t, last_, angles_);
  else angles_ = joint_angles(model_, posture_at(sequence_, t));
  std::vector<uint8_t> data;
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    double counts = std::round(models::angle_to_counts(angles_[i]));
    goals_[i] = static_cast<uint16_t>(counts < 0 ? 0 : (counts > 1023 ? 1023 : counts));
    data.push_back(static_cast<uint8_t>(goals_[i]));
    data.push_back(static_cast<uint8_t>(goals_[i] >> 8));
  }
  uint8_t n = static_cast<uint8_t>(ids_.size());
  master_.sync_write(kGoalPosition, 2, ids_.data(), data.data(), n);
  if (!torque_sent_ && sequence_ != Sequence::kLimp) {
    // Goals first, then torque: the joints hold the posture from the start.
    std::vector<uint8_t> on(ids_.size(), 1);
    master_.sync_write(kTorqueEnable, 1, ids_.data(), on.data(), n);
    torque_sent_ = true;
  }
  RobotReading r;
  uint8_t b[8] = {};  // pitch, roll (0.01 deg), pitch and roll rates (0.1 deg/s)
  r.imu_answered = master_.read(model_.imu_board_id, kPitch, 8, b) == dxl::Result::kOk;
  if (r.imu_answered) {
    r.imu_pitch_deg = static_cast<int16_t>(b[0] | (b[1] << 8)) / 100.0;
    r.imu_roll_deg = static_cast<int16_t>(b[2] | (b[3] << 8)) / 100.0;
    r.imu_pitch_rate_dps = static_cast<int16_t>(b[4] | (b[5] << 8)) / 10.0;
    r.imu_roll_rate_dps = static_cast<int16_t>(b[6] | (b[7] << 8)) / 10.0;
  } else {
    ++failed_;
  }
  uint8_t contact = 0;
  r.feet_answered = master_.read(model_.feet_board_id, kFootContact, 1, &contact) == dxl::Result::kOk;
  if (r.feet_answered) r.feet_contact = contact;
  else ++failed_;
  if (motion_) {
    r.positions_answered = true;
    for (uint8_t id : motion_->watched_servos()) {
      uint8_t p[2] = {};
      bool ok = master_.read(id, kPresentPosition, 2, p) == dxl::Result::kOk;
      if (!ok) ++failed_;
      r.positions_answered = r.positions_answered && ok;
      r.positions_rad.push_back(models::counts_to_angle(static_cast<uint16_t>(p[0] | (p[1] << 8))));
    }
  }
  if (motion_) motion_->read_bus(master_);
  sample(t, r);
  last_ = r;
  return !stop_;
}

}  // namespace host
