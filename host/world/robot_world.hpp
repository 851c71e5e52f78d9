// Robots on the field, stepped on the simulation's clock (`--world field`):
// the Physics world, the Field and the Robots (one, or several: each its
// own RobotModel instance and start pose, colliding with the others and the
// ball), one physics step every Physics::step_size() of scheduler time,
// pushes at given times.
//
//   mcu::host::Scheduler scheduler;
//   host::world::RobotWorld world(scheduler, host::world::fumanoid2009(), seed);
//   world.add_robot(host::world::fumanoid2009(), {1.5, 0, 3.14});  // a second one (optional)
//   world.robot(k).attach_servo(chip, id);   // each device, then power the chips on
//   world.start();
//   scheduler.run_until(...);
//
// Like the Bench, it must outlive the scheduler's run or be destroyed first
// (its periodic event checks a flag).
#pragma once
#include <memory>
#include <vector>
#include "host/world/field.hpp"
#include "host/world/physics.hpp"
#include "host/world/robot.hpp"
#include "mcu/host/scheduler.hpp"

namespace host {
namespace world {

// Where the robot stands at the start (m, m, rad about +z); pitch and roll
// (rad, turned about the trunk's y then x before the yaw) lay it down: the
// model so turned is put on the carpet (robot_sim --lying).
struct StartPose {
  double x = 0, y = 0, yaw = 0;
  double pitch = 0, roll = 0;
};

struct Push {
  double time_s;
  double impulse[3];  // N s, on the trunk
  std::size_t robot = 0;  // which one (add_robot's order, the first 0)
  bool robot_frame = false;  // x, y turned by the robot's trunk heading (yaw) at the push's time
  // 0: the whole impulse in the one physics step at time_s (a spike: the
  // harshest shape); else spread evenly over the steps of duration_s from
  // time_s on (a hand's push: 2 N s over 0.1 s is 20 N), the direction
  // taken once, at time_s.
  double duration_s = 0;
  double yaw = 0;  // the heading at time_s (robot_frame; set then)
  int given = 0;    // physics steps of it given so far
};

class RobotWorld {
 public:
  RobotWorld(mcu::host::Scheduler& scheduler, const RobotModel& model, uint64_t seed,
             double step_s = Physics::kDefaultStep, ContactSettings contact = {}, StartPose start = {});
  ~RobotWorld();
  RobotWorld(const RobotWorld&) = delete;
  RobotWorld& operator=(const RobotWorld&) = delete;

  // Another robot (before start()); returns its index.
  std::size_t add_robot(const RobotModel& model, StartPose start);
  void add_push(const Push& push) { pushes_.push_back(push); }
  void start();

  Physics& physics() { return physics_; }
  Field& field() { return field_; }
  std::size_t robots() const { return robots_.size(); }
  Robot& robot(std::size_t k = 0) { return *robots_[k]; }
  const Robot& robot(std::size_t k = 0) const { return *robots_[k]; }
  uint64_t steps() const { return physics_.steps(); }

 private:
  void step();

  mcu::host::Scheduler& scheduler_;
  Physics physics_;
  Field field_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<Push> pushes_;
  std::shared_ptr<bool> alive_;
  bool started_ = false;
};

}  // namespace world
}  // namespace host
