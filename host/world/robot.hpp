// A robot of robot_model.hpp built in a Physics world, with its devices in
// the loop: every joint driven by the chip of its servo through the motor
// model, the IMU board fed from the trunk's motion, the feet board's buttons
// from the soles' contacts. Nothing else moves a joint: the chips' PWM is
// the only input, and they take commands only from the bus.
//
// Per physics step (world::RobotWorld calls them around Physics::step):
//   before_step()  each servo: the half-bridges' terminals -> the hinge's
//                  motor row (drive torque K V/R and damping K^2/R +
//                  viscous, integrated implicitly by ODE), the gear's
//                  Coulomb friction as an angular motor row
//   after_step()   each servo: pot, current, heat from the hinge (ServoModel::
//                  follow); the IMU from the trunk; the foot buttons
#pragma once
#include <ode/ode.h>
#include <array>
#include <cmath>
#include <memory>
#include <vector>
#include "host/models/imu_model.hpp"
#include "host/models/servo_model.hpp"
#include "host/world/physics.hpp"
#include "host/world/robot_model.hpp"
#include "mcu/host/chip.hpp"

namespace host {
namespace world {

struct Pose {
  double position[3];
  double rotation[9];  // row-major, world from body
};
// The body's x axis's direction on the carpet, rad about +z (its yaw).
inline double heading(const Pose& p) { return std::atan2(p.rotation[3], p.rotation[0]); }

class Robot {
 public:
  // Builds the model standing at (x, y) facing `yaw_rad`; with a pitch or a
  // roll (rad, about the trunk's y, then x) turned over and put on the
  // ground, lying.
  Robot(Physics& physics, const RobotModel& model, double x = 0.0, double y = 0.0, double yaw_rad = 0.0,
        double pitch_rad = 0.0, double roll_rad = 0.0);
  ~Robot();
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  // The servo `id`'s chip drives its joint. The pot reads the joint now
  // (call before chip.power_on()).
  void attach_servo(mcu::host::Chip& chip, uint8_t id, models::ServoModelOptions options = {});
  void attach_imu(mcu::host::Chip& chip, models::ImuOptions options = {});
  // The feet board: channel 4 x foot + corner, a button to ground (low = pressed).
  void attach_feet(mcu::host::Chip& chip);

  void before_step();
  void after_step();
  // An impulse (N s) on the trunk's centre of mass, spread over the next step.
  void push(const double impulse[3]);

  const RobotModel& model() const { return model_; }
  std::size_t joints() const { return model_.bodies.size() - 1; }
  double joint_angle(std::size_t body) const;  // rad, body 1..; 0 in the standing pose
  uint8_t joint_servo(std::size_t body) const { return model_.bodies[body].servo_id; }
  Pose body_pose(std::size_t body) const;
  Pose trunk_pose() const { return body_pose(0); }
  // The world velocity (m/s) of the world point `at` moving with the body,
  // and the body's angular velocity (rad/s, world axes): ODE's.
  void body_velocity(std::size_t body, const double at[3], double linear[3], double angular[3]) const;
  void centre_of_mass(double out[3]) const;
  // The trunk's pitch (forward lean +) and roll (lean right +), rad, as the
  // IMU board defines them: from the up vector in trunk axes.
  void trunk_tilt(double& pitch, double& roll) const;
  double trunk_tilt_from_vertical() const;  // rad
  // ODE's contact at corner (0..3, FootSpec order) of foot (0 left, 1 right)
  // during the last step.
  bool foot_contact(int foot, int corner) const;
  uint8_t foot_contact_bits() const;  // bit 4 x foot + corner
  models::ServoModel* servo(uint8_t id);
  // What the IMU board sensed in the last step: specific force (m/s^2) and
  // angular velocity (rad/s) in its axes (for tests and a second board).
  void imu_input(double specific_force[3], double angular_velocity[3]) const {
    for (int i = 0; i < 3; ++i) {
      specific_force[i] = imu_force_[i];
      angular_velocity[i] = imu_rate_[i];
    }
  }
  std::size_t servos_attached() const { return drives_.size(); }

 private:
  struct Drive {
    std::size_t body;
    dJointID hinge;
    dJointID friction;
    std::unique_ptr<models::ServoModel> model;
  };
  void imu_step();
  void feet_step();

  Physics& physics_;
  RobotModel model_;
  std::vector<dBodyID> bodies_;
  std::vector<dJointID> hinges_;  // [body], hinges_[0] unused
  std::vector<Drive> drives_;
  std::array<std::array<int, 4>, 2> foot_sensors_{};
  mcu::host::Chip* imu_chip_ = nullptr;
  std::unique_ptr<models::ImuModel> imu_;
  double imu_velocity_[3] = {0, 0, 0};  // of the IMU point, last step
  double imu_force_[3] = {0, 0, 0};
  double imu_rate_[3] = {0, 0, 0};
  bool imu_started_ = false;
  mcu::host::Chip* feet_chip_ = nullptr;
  uint8_t feet_written_ = 0;
  bool feet_started_ = false;
  double push_force_[3] = {0, 0, 0};
  bool pushing_ = false;
};

}  // namespace world
}  // namespace host
