#include "robot_world.hpp"

#include <algorithm>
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
  for (Push& p : pushes_) {
    if (p.robot >= robots_.size()) continue;
    // A spike in the first step from its time on; with a duration that step
    // and the next ones, duration_s / h steps in all, each its share.
    const int steps = p.duration_s > 0 ? std::max(1, static_cast<int>(std::lround(p.duration_s / h))) : 1;
    const bool starts = p.given == 0 && p.time_s > now - h && p.time_s <= now;
    if (!starts && !(p.given > 0 && p.given < steps)) continue;
    Robot& robot = *robots_[p.robot];
    if (starts) p.yaw = heading(robot.trunk_pose());
    ++p.given;
    double impulse[3] = {p.impulse[0] / steps, p.impulse[1] / steps, p.impulse[2] / steps};
    if (p.robot_frame) {
      const double x = impulse[0], y = impulse[1];
      impulse[0] = std::cos(p.yaw) * x - std::sin(p.yaw) * y;
      impulse[1] = std::sin(p.yaw) * x + std::cos(p.yaw) * y;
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
