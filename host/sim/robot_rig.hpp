// Robots with all their devices, ready to run: the scheduler, the world
// (field and robots in ODE), and per robot its own bus, a chip per device
// (either backend) provisioned with its ID and settings and powered on, and
// the master's port. robot_sim's field runs and the tests build it the same
// way; a match (match_run.hpp) has several robots, each on its own bus, all
// on the one scheduler and in the one world.
//
//   host::RobotRig rig(options);     // throws std::runtime_error on a bad setup
//   rig.world().start();
//   host::Master master(rig.port());  // rig.port(k): robot k's
//   ... packets; rig.scheduler().run_until(...)
#pragma once
#include <memory>
#include <vector>
#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/sim/options.hpp"
#include "host/world/robot_world.hpp"
#include "mcu/host/chip.hpp"

namespace host {

class RobotRig {
 public:
  // The robot of options.robot on the field, options.seed, options.backend,
  // options.pushes, options.baud_register.
  explicit RobotRig(const Options& options);
  // Several robots of options.robot, robot k standing at starts[k] (robot 0
  // exactly as the one of the constructor above, with options.pushes); the
  // others' devices get other seeds and tick phases.
  RobotRig(const Options& options, const std::vector<world::StartPose>& starts);
  ~RobotRig();
  RobotRig(const RobotRig&) = delete;
  RobotRig& operator=(const RobotRig&) = delete;

  Scheduler& scheduler() { return scheduler_; }
  std::size_t robots() const { return members_.size(); }
  Bus& bus(std::size_t k = 0) { return members_[k]->bus; }
  BusMaster& port(std::size_t k = 0) { return members_[k]->port; }
  world::RobotWorld& world() { return *world_; }
  world::Robot& robot(std::size_t k = 0) { return world_->robot(k); }
  const world::RobotModel& model() const { return world_->robot().model(); }
  mcu::host::Chip* chip(uint8_t id, std::size_t k = 0);  // nullptr: no device with that ID
  std::size_t devices(std::size_t k = 0) const { return members_[k]->chips.size(); }

 private:
  // One robot's bus, its master's port and its devices.
  struct Member {
    explicit Member(Scheduler& scheduler, uint8_t baud) : bus(scheduler), port(scheduler, bus, baud) {}
    Bus bus;
    BusMaster port;
    std::vector<std::unique_ptr<mcu::host::Chip>> chips;
    std::vector<uint8_t> ids;
  };
  void add_devices(const Options& options, std::size_t k);

  Scheduler scheduler_;
  // Declared before the world: the world's servo models go first, and
  // unhook themselves from chips that still exist (as a Bench's do).
  std::vector<std::unique_ptr<Member>> members_;
  std::unique_ptr<world::RobotWorld> world_;
};

}  // namespace host
