// Robots with all their devices, ready to run: the scheduler, the world
// (field and robots in ODE), and per robot its own bus, a chip per device
// (either backend) provisioned with its ID and settings and powered on, and
// the master's port. Every robot's bus has its vision module (vision_fw,
// id 200) with its own camera: show_camera() puts a render of the robot's
// head camera before it (docs/vision_fw.md, docs/playing.md). robot_sim's field runs and the tests build it the same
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
namespace simavr {
class CameraPart;
class TwiPart;
}  // namespace simavr
namespace vision {
class CameraRegisters;
class RenderFeed;
}  // namespace vision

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

  // Robot k's vision module: its camera shows `stream` (120 x 320 nibbles,
  // host/world/camera.hpp's) from its next frame on: on the host backend
  // that frame is due now (the build's frames take no simulated time), in
  // simavr at the camera part's next VSYNC. Throws std::invalid_argument
  // on another size.
  void show_camera(const std::vector<uint8_t>& stream, std::size_t k = 0);
  // From a frame's start on the camera to its results on the bus: 0 on the
  // host backend, the camera part's frame (kVisionCamera) in simavr.
  double vision_frame_s() const;
  static constexpr uint8_t kVisionId = 200;  // the module's factory ID (vision_fw/control_table.def)

 private:
  // One robot's bus, its master's port and its devices.
  struct Member {
    Member(Scheduler& scheduler, uint8_t baud);
    ~Member();
    Bus bus;
    BusMaster port;
    std::unique_ptr<vision::RenderFeed> feed;  // the host build's camera: outlives its chip
    std::unique_ptr<vision::CameraRegisters> registers;  // the camera's on the module's TWI: outlives it
    std::vector<std::unique_ptr<mcu::host::Chip>> chips;
    std::vector<uint8_t> ids;
    std::unique_ptr<simavr::CameraPart> camera;  // simavr's, on its chip's pins: goes first
    std::unique_ptr<simavr::TwiPart> twi;        // simavr's, on its chip's TWI: goes first
  };
  void add_vision(const Options& options, std::size_t k, std::size_t index);
  void add_devices(const Options& options, std::size_t k);

  Backend backend_ = Backend::kHost;
  Scheduler scheduler_;
  // Declared before the world: the world's servo models go first, and
  // unhook themselves from chips that still exist (as a Bench's do).
  std::vector<std::unique_ptr<Member>> members_;
  std::unique_ptr<world::RobotWorld> world_;
};

}  // namespace host
