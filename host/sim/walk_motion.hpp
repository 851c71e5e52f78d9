// robot_sim --controller walk: cm5_os's walking engine (cm5_os/walk/
// walk_engine.hpp, instantiated for double) as the master's Motion. Each
// control period it gets the last period's reading (the fourteen leg
// servos' present positions, the feet board's contacts) and gives every
// servo's goal: the legs from the engine, arms and neck at 0.
#pragma once
#include <string>
#include <vector>
#include "cm5_os/walk/walk_engine.hpp"
#include "host/sim/robot_script.hpp"

namespace host {

class WalkMotion : public Motion {
 public:
  // Throws std::runtime_error when the model has no 7-servo legs.
  WalkMotion(const world::RobotModel& model, const walk::WalkParameters<double>& parameters);

  void set_command(const walk::WalkCommand<double>& c) { engine_.set_command(c); }
  const walk::WalkState<double>& state() const { return engine_.state(); }
  double energy_error() const { return engine_.energy_error(); }
  const std::vector<uint8_t>& watched_servos() const override { return watched_; }
  void goals(double t, const RobotReading& last, std::vector<double>& angles) override;

 private:
  walk::WalkEngine<double> engine_;
  std::vector<uint8_t> watched_;    // left leg's 7, then the right's
  std::vector<int> goal_index_[2];  // [side][servo] -> index in servo_ids()
  int shoulder_index_[2] = {-1, -1};
  std::size_t servos_ = 0;
};

// The engine's parameters from robot_sim's options: --walk-off NAMES (sync,
// ankle, step, stance, frontal, all) and --walk-set NAME=V,... (numbers;
// step_control=energy|angle picks 7.5.3's variant) False with
// `error` on an unknown name or a bad value.
bool walk_parameters(const std::string& off, const std::string& set, walk::WalkParameters<double>& out,
                     std::string& error);
// The --walk-set names, for the usage text and the docs.
std::string walk_parameter_names();

}  // namespace host
