#include "walk_motion.hpp"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace host {

namespace {

const char* const kLegBodies[walk::kLegServos] = {"hip_yaw", "hip_roll", "thigh", "knee_link",
                                                  "shank",   "ankle",    "foot"};

struct NamedParameter {
  const char* name;
  double walk::WalkParameters<double>::*member;
};
const NamedParameter kNamed[] = {
    {"step_period", &walk::WalkParameters<double>::step_period},
    {"crouch", &walk::WalkParameters<double>::crouch},
    {"clearance", &walk::WalkParameters<double>::clearance},
    {"swing_end", &walk::WalkParameters<double>::swing_end},
    {"arm_swing", &walk::WalkParameters<double>::arm_swing},
    {"swing_level", &walk::WalkParameters<double>::swing_level},
    {"sync_min_phase", nullptr},
    {"sync_max_wait", nullptr},
    {"sway", &walk::WalkParameters<double>::sway},
    {"torso_lean", &walk::WalkParameters<double>::torso_lean},
    {"lean_per_vx", &walk::WalkParameters<double>::lean_per_vx},
    {"start_time", &walk::WalkParameters<double>::start_time},
    {"accel_x", &walk::WalkParameters<double>::accel_x},
    {"accel_y", &walk::WalkParameters<double>::accel_y},
    {"accel_yaw", &walk::WalkParameters<double>::accel_yaw},
    {"ankle_kp", &walk::WalkParameters<double>::ankle_kp},
    {"gyro_pitch", &walk::WalkParameters<double>::gyro_pitch},
    {"gyro_roll", &walk::WalkParameters<double>::gyro_roll},
    {"gyro_step", &walk::WalkParameters<double>::gyro_step},
    {"gyro_step_max", &walk::WalkParameters<double>::gyro_step_max},
    {"capture_pitch", &walk::WalkParameters<double>::capture_pitch},
    {"capture_max", &walk::WalkParameters<double>::capture_max},
    {"sag_tilt", &walk::WalkParameters<double>::sag_tilt},
    {"sag_spread", &walk::WalkParameters<double>::sag_spread},
    {"sag_learn", &walk::WalkParameters<double>::sag_learn},
    {"sag_lead", &walk::WalkParameters<double>::sag_lead},
    {"sag_gain", &walk::WalkParameters<double>::sag_gain},
    {"sag_max", &walk::WalkParameters<double>::sag_max},
    {"sag_hold", &walk::WalkParameters<double>::sag_hold},
    {"sag_clearance", &walk::WalkParameters<double>::sag_clearance},
    {"sag_steps", &walk::WalkParameters<double>::sag_steps},
    {"sag_steps_back", &walk::WalkParameters<double>::sag_steps_back},
    {"sag_pitch", &walk::WalkParameters<double>::sag_pitch},
    {"sag_hurry", &walk::WalkParameters<double>::sag_hurry},
    {"capture_roll", &walk::WalkParameters<double>::capture_roll},
    {"capture_roll_band", &walk::WalkParameters<double>::capture_roll_band},
    {"capture_roll_max", &walk::WalkParameters<double>::capture_roll_max},
    {"upright", &walk::WalkParameters<double>::upright},
    {"push_tilt", &walk::WalkParameters<double>::push_tilt},
    {"width", &walk::WalkParameters<double>::width},
    {"width_vx", &walk::WalkParameters<double>::width_vx},
    {"width_fade", &walk::WalkParameters<double>::width_fade},
    {"width_per_yaw", &walk::WalkParameters<double>::width_per_yaw},
    {"width_rate", &walk::WalkParameters<double>::width_rate},
    {"width_from", &walk::WalkParameters<double>::width_from},
    {"catch_tilt", &walk::WalkParameters<double>::catch_tilt},
    {"catch_lead", &walk::WalkParameters<double>::catch_lead},
    {"catch_step", &walk::WalkParameters<double>::catch_step},
    {"catch_delay", &walk::WalkParameters<double>::catch_delay},
    {"catch_wait", &walk::WalkParameters<double>::catch_wait},
    {"step_gain", &walk::WalkParameters<double>::step_gain},
    {"step_control", nullptr},  // energy (fig. 7.11) or angle (eq. 7.29)
    {"energy_gain", &walk::WalkParameters<double>::energy_gain},
    {"energy_smoothing", &walk::WalkParameters<double>::energy_smoothing},
    {"energy_max", &walk::WalkParameters<double>::energy_max},
    {"stance_ke", &walk::WalkParameters<double>::stance_ke},
    {"stance_ktheta", &walk::WalkParameters<double>::stance_ktheta},
    {"frontal_gain", &walk::WalkParameters<double>::frontal_gain},
    {"frontal_smoothing", &walk::WalkParameters<double>::frontal_smoothing},
    {"clearance_min", &walk::WalkParameters<double>::clearance_min},
    {"clearance_max", &walk::WalkParameters<double>::clearance_max},
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t comma = text.find(',', begin);
    if (comma == std::string::npos) comma = text.size();
    if (comma > begin) parts.push_back(text.substr(begin, comma - begin));
    begin = comma + 1;
  }
  return parts;
}

}  // namespace

WalkMotion::WalkMotion(const world::RobotModel& model, const walk::WalkParameters<double>& parameters)
    : engine_(parameters), servos_(model.servo_ids().size()) {
  const char* sides[2] = {"left_", "right_"};  // walk::Side order
  for (int s = 0; s < 2; ++s) {
    for (const char* part : kLegBodies) {
      int body = model.body_index(std::string(sides[s]) + part);
      if (body < 1) throw std::runtime_error("--controller walk needs legs of 7 servos (fumanoid2009): " + model.name +
                                             " has no " + sides[s] + part);
      watched_.push_back(model.bodies[static_cast<std::size_t>(body)].servo_id);
      goal_index_[s].push_back(body - 1);  // servo_ids() is the bodies after the trunk
    }
    int shoulder = model.body_index(std::string(sides[s]) + "shoulder");
    if (shoulder >= 1) shoulder_index_[s] = shoulder - 1;
  }
}

void WalkMotion::goals(double /*t*/, const RobotReading& last, std::vector<double>& angles) {
  walk::WalkInput<double> in;
  in.dt = RobotScript::kPeriodS;
  in.joints_valid = last.positions_answered && last.positions_rad.size() == watched_.size();
  if (in.joints_valid)
    for (int s = 0; s < 2; ++s)
      for (uint8_t j = 0; j < walk::kLegServos; ++j) in.joints[s][j] = last.positions_rad[s * walk::kLegServos + j];
  // Read a few ms into the last period; these goals act from now on and the
  // servo follows in about another period.
  in.joints_age = 2 * RobotScript::kPeriodS;
  in.contacts = last.feet_answered ? last.feet_contact : 0;
  in.imu_valid = last.imu_answered;
  in.trunk_pitch = last.imu_pitch_deg * 3.14159265358979323846 / 180.0;
  in.trunk_roll = last.imu_roll_deg * 3.14159265358979323846 / 180.0;
  in.pitch_rate = last.imu_pitch_rate_dps * 3.14159265358979323846 / 180.0;
  in.roll_rate = last.imu_roll_rate_dps * 3.14159265358979323846 / 180.0;
  walk::WalkOutput<double> out;
  engine_.step(in, out);
  angles.assign(servos_, 0.0);
  for (int s = 0; s < 2; ++s)
    for (uint8_t j = 0; j < walk::kLegServos; ++j)
      angles[static_cast<std::size_t>(goal_index_[s][j])] = out.joints[s][j];
  for (int s = 0; s < 2; ++s)
    if (shoulder_index_[s] >= 0) angles[static_cast<std::size_t>(shoulder_index_[s])] = out.shoulder_pitch[s];
}

bool walk_parameters(const std::string& off, const std::string& set, walk::WalkParameters<double>& p,
                     std::string& error) {
  for (const std::string& name : split(off)) {
    bool all = name == "all";
    bool known = all;
    if (all || name == "sync") p.contact_sync = false, known = true;
    if (all || name == "ankle") p.ankle_control = false, known = true;
    if (all || name == "step") p.step_length_control = false, known = true;
    if (all || name == "stance") p.stance_length_control = false, known = true;
    if (all || name == "frontal") p.frontal_limit = false, known = true;
    if (all || name == "gyro") p.gyro_damping = false, known = true;
    if (all || name == "capture") p.capture_step = false, known = true;
    if (name == "imu") p.stance_from_imu = false, known = true;
    if (!known) {
      error = "--walk-off '" + name + "': sync, ankle, step, stance, frontal, gyro, capture, all, or imu (the stance angle from the joints alone)";
      return false;
    }
  }
  for (const std::string& item : split(set)) {
    std::size_t eq = item.find('=');
    std::string name = item.substr(0, eq);
    const NamedParameter* found = nullptr;
    for (const NamedParameter& n : kNamed)
      if (name == n.name) found = &n;
    if (!found || eq == std::string::npos) {
      error = "--walk-set '" + item + "': expected NAME=VALUE, NAME one of " + walk_parameter_names();
      return false;
    }
    std::string text = item.substr(eq + 1);
    if (name == "step_control") {
      if (text != "energy" && text != "angle") {
        error = "--walk-set '" + item + "': step_control is energy (fig. 7.11) or angle (eq. 7.29)";
        return false;
      }
      p.step_energy = text == "energy";
      continue;
    }
    errno = 0;
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || errno != 0 || *end != '\0' || !(v > -100 && v < 100)) {
      error = "--walk-set '" + item + "': the value must be a number between -100 and 100";
      return false;
    }
    if (found->member) p.*(found->member) = v;
    else if (name == "sync_min_phase") p.sync.min_phase = v;
    else p.sync.max_wait = v;
  }
  if (!(p.step_period > 0.05) || !(p.start_time > 0) || !(p.crouch_time > 0)) {
    error = "--walk-set: step_period must be over 0.05 s and start_time positive";
    return false;
  }
  if (!(p.width >= 0 && p.width <= 0.3) || !(p.width_fade >= 0) || !(p.catch_tilt >= 0) || !(p.catch_lead >= 0) ||
      !(p.catch_delay >= 0) || !(p.catch_wait >= 0)) {
    error = "--walk-set: width must be 0 to 0.3 rad, width_fade, catch_tilt, catch_lead, catch_delay and catch_wait not negative";
    return false;
  }
  if (!(p.sag_tilt >= 0) || !(p.sag_lead >= 0) || !(p.sag_max >= 0) || !(p.sag_hold >= 0 && p.sag_hold <= 1) ||
      !(p.sag_clearance >= 0 && p.sag_clearance <= 1) || !(p.sag_steps >= 1 && p.sag_steps <= 3) ||
      !(p.sag_steps_back >= 1 && p.sag_steps_back <= 3) ||
      !(p.sag_spread >= 0) || !(p.sag_learn >= 0 && p.sag_learn <= 1) || !(p.sag_hurry >= 0 && p.sag_hurry <= 3)) {
    error = "--walk-set: sag_tilt, sag_spread, sag_lead and sag_max not negative, sag_learn, sag_hold and sag_clearance "
            "0 to 1, sag_hurry 0 to 3, sag_steps and sag_steps_back 1 to 3";
    return false;
  }
  return true;
}

std::string walk_parameter_names() {
  std::string names;
  for (const NamedParameter& n : kNamed) names += (names.empty() ? "" : ", ") + std::string(n.name);
  return names;
}

}  // namespace host
