#include "robot_world.hpp"

#include <cmath>

namespace host {
namespace world {

RobotWorld::RobotWorld(mcu::host::Scheduler& scheduler, const RobotModel& model, uint64_t seed, double step_s,
                       ContactSettings contact, StartPose start)
    : scheduler_(scheduler),
      physics_(seed, step_s, contact),
      // The robot at the centre spot facing the yellow goal, the ball 0.5 m ahead.
      field_(physics_),
      alive_(std::make_shared<bool>(true)) {
  add_robot(model, start);
}

std::size_t RobotWorld::add_robot(const RobotModel& model, StartPose start) {
  robots_.push_back(std::make_unique<Robot>(physics_, model, start.x, start.y, start.yaw, start.pitch, start.roll));
  return robots_.size() - 1;
}

RobotWorld::~RobotWorld() { *alive_ = false; }

void RobotWorld::start() {
  if (started_) return;
  started_ = true;
  mcu::host::Time period = static_cast<mcu::host::Time>(std::llround(physics_.step_size() * 1e12));
  struct Tick {
    RobotWorld* world;
    mcu::host::Time period;
    std::shared_ptr<bool> alive;
    void operator()() const {
      if (!*alive) return;
      world->step();
      world->scheduler_.after(period, *this);
    }
  };
  scheduler_.after(period, Tick{this, period, alive_});
}

void RobotWorld::step() {
  double now = mcu::host::seconds(scheduler_.now());
  double h = physics_.step_size();
  for (const Push& p : pushes_)
    if (p.time_s > now - h && p.time_s <= now && p.robot < robots_.size()) {  // the first step from its time on
      Robot& robot = *robots_[p.robot];
      double impulse[3] = {p.impulse[0], p.impulse[1], p.impulse[2]};
      if (p.robot_frame) {
        const double yaw = heading(robot.trunk_pose());
        impulse[0] = std::cos(yaw) * p.impulse[0] - std::sin(yaw) * p.impulse[1];
        impulse[1] = std::sin(yaw) * p.impulse[0] + std::cos(yaw) * p.impulse[1];
      }
      robot.push(impulse);
    }
  for (auto& r : robots_) r->before_step();
  physics_.step();
  for (auto& r : robots_) r->after_step();
  field_.after_step();
}

}  // namespace world
}  // namespace host
