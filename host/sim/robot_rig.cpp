#include "robot_rig.hpp"

#include <stdexcept>
#include <utility>
#include <string>

#include "host/sim/provision.hpp"
#include "host/sim/servo_images.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/simavr/twi_part.hpp"
#include "host/vision/camera_registers.hpp"
#include "host/vision/frame_feed.hpp"
#include "mcu/host/mcu.hpp"
#include "vision_fw/host/camera_feed.hpp"

extern const mcu::host::Firmware io_fw_firmware;
extern const mcu::host::Firmware vision_fw_firmware;

namespace host {

namespace {

using mcu::host::kUs;
using mcu::host::Time;
constexpr uint8_t kChannelMode0 = 6, kDigitalIn = 0;  // io_fw/control_table.def

struct Device {
  uint8_t id;
  const mcu::host::Firmware* firmware;
  std::string name;
  ServoSettings settings;
};

std::unique_ptr<mcu::host::Chip> make_chip(const Options& o, const Device& d, Scheduler& scheduler, std::size_t index,
                                          std::size_t robot) {
  // The boards' ticks are not in step.
  Time phase = static_cast<Time>(index) * 37 * kUs + static_cast<Time>(robot) * 11 * kUs;
  if (o.backend == Backend::kSimavr)
    return simavr::make_avr_chip(scheduler, o.avr_dir + "/" + d.firmware->name + ".elf", d.name, phase);
  return std::make_unique<mcu::host::Mcu>(scheduler, *d.firmware, d.name, 512, phase);
}

// The vision module's camera in simavr: lines of 16,000 cycles, not the
// part's default 14,000 - the busy view's worst line needs 9,300 alone,
// and the robot's bus (two fifths of its time taken, every byte an
// interrupt the module hears) costs the module cycles during a frame
// (docs/vision_fw.md, "The bus and the camera"), as in
// tests/support/simavr_vision_on_bus.hpp; and 150 lines, not 140, so the
// results stay whole for 20 ms after a frame (the blanking, to the next
// VSYNC): a master polling once a 10 ms period finds each frame's end
// with time left to read its list. 2.4 M cycles: 150 ms, 6.7 frames/s.
simavr::CameraTiming vision_camera() {
  simavr::CameraTiming timing;
  timing.line_cycles = 16000;
  timing.lines_per_frame = 150;
  return timing;
}

// The robot's devices: its servos, the IMU board, the feet board (all 8
// channels digital in), each answering at once (return delay 0) as a
// walking robot's bus needs.
std::vector<Device> devices_of(const world::RobotModel& m, uint8_t baud) {
  std::vector<Device> out;
  for (std::size_t i = 1; i < m.bodies.size(); ++i) {
    const world::BodySpec& b = m.bodies[i];
    Device d{b.servo_id, &servo_firmware(b.kind), "servo" + std::to_string(b.servo_id), {}};
    out.push_back(d);
  }
  Device imu{m.imu_board_id, &io_fw_firmware, "imu_board", {}};
  imu.settings.factory_id = 100;
  out.push_back(imu);
  Device feet{m.feet_board_id, &io_fw_firmware, "feet_board", {}};
  feet.settings.factory_id = 100;
  for (uint8_t c = 0; c < 8; ++c) feet.settings.writes.push_back({static_cast<uint8_t>(kChannelMode0 + c), kDigitalIn});
  out.push_back(feet);
  for (Device& d : out) {
    d.settings.id = d.id;
    d.settings.baud_register = baud;
    d.settings.return_delay = 0;
  }
  return out;
}

}  // namespace

namespace {

world::StartPose start_of(const Options& o) {
  const double kDeg = 3.14159265358979323846 / 180.0;
  world::StartPose start{o.start[0], o.start[1], o.start[2] * kDeg};
  // Lying: turned a quarter about the trunk's y (on the back: the chest up)
  // or x (on the right side: the left one up).
  if (o.lying == "back") start.pitch = -90 * kDeg;
  if (o.lying == "front") start.pitch = 90 * kDeg;
  if (o.lying == "right") start.roll = 90 * kDeg;
  if (o.lying == "left") start.roll = -90 * kDeg;
  return start;
}

}  // namespace

RobotRig::RobotRig(const Options& o) : RobotRig(o, {start_of(o)}) {}

RobotRig::RobotRig(const Options& o, const std::vector<world::StartPose>& starts) : backend_(o.backend) {
  if (starts.empty()) throw std::runtime_error("no robot to start");
  world::RobotModel model;
  if (!world::robot_model(o.robot, model)) throw std::runtime_error("no robot '" + o.robot + "'");
  world_ = std::make_unique<world::RobotWorld>(scheduler_, model, o.seed, world::Physics::kDefaultStep,
                                               world::ContactSettings{}, starts[0]);
  for (std::size_t k = 1; k < starts.size(); ++k) world_->add_robot(model, starts[k]);
  for (const PushSpec& p : o.pushes) {
    world::Push push{p.time_s, {p.impulse[0], p.impulse[1], p.impulse[2]}};
    push.robot_frame = p.robot_frame;
    push.duration_s = p.duration_s;
    world_->add_push(push);
  }
  for (std::size_t k = 0; k < starts.size(); ++k) add_devices(o, k);
}

// Robot k's bus and devices. Robot 0's names, seeds and tick phases are the
// single robot's; robot k's seeds are 10^6 k further on, its boards' ticks
// 11 us k later, its chips named "r<k+1>.servo<id>" and so on.
void RobotRig::add_devices(const Options& o, std::size_t k) {
  members_.push_back(std::make_unique<Member>(scheduler_, o.baud_register));
  Member& member = *members_.back();
  world::Robot& robot = world_->robot(k);
  const world::RobotModel& model = robot.model();
  const uint64_t seed = o.seed * 1000 + 1000000 * k;
  std::vector<Device> devices = devices_of(model, o.baud_register);
  for (std::size_t i = 0; i < devices.size(); ++i) {
    Device& d = devices[i];
    if (k > 0) d.name = "r" + std::to_string(k + 1) + "." + d.name;
    std::string error;
    std::vector<uint8_t> image = provisioned_eeprom(*d.firmware, d.settings, error);
    if (image.empty()) throw std::runtime_error(d.name + ": " + error);
    member.chips.push_back(make_chip(o, d, scheduler_, i, k));
    member.ids.push_back(d.id);
    mcu::host::Chip& chip = *member.chips.back();
    if (!chip.load_eeprom(image)) throw std::runtime_error(chip.name() + ": EEPROM image does not fit");
    chip.attach(member.bus);
    if (d.id == model.imu_board_id) {
      models::ImuOptions imu;
      imu.seed = seed + d.id;
      robot.attach_imu(chip, imu);
    } else if (d.id == model.feet_board_id) {
      robot.attach_feet(chip);
    } else {
      models::ServoModelOptions servo;
      servo.seed = seed + d.id;
      robot.attach_servo(chip, d.id, servo);
    }
    chip.power_on();
  }
  add_vision(o, k, devices.size());
}

// Robot k's vision module (thesis 10: a slave on the servo bus) and its
// camera. Each run starts with an erased EEPROM, so the module has its
// factory settings (docs/vision_fw.md) and the master sets what it needs
// at start-up.
void RobotRig::add_vision(const Options& o, std::size_t k, std::size_t index) {
  Member& member = *members_[k];
  const std::string name = (k > 0 ? "r" + std::to_string(k + 1) + "." : std::string()) + "vision";
  const Time phase = static_cast<Time>(index) * 37 * kUs + static_cast<Time>(k) * 11 * kUs;
  // The camera's register file on the module's TWI (docs/vision_fw.md,
  // "Camera registers"): the start-up table at reset, dxl's camera_value.
  member.registers = std::make_unique<vision::CameraRegisters>();
  if (o.backend == Backend::kSimavr) {
    auto chip = std::make_unique<simavr::AvrChip>(scheduler_, o.avr_dir + "/vision_fw.elf", name, phase);
    member.twi = std::make_unique<simavr::TwiPart>(*chip, *member.registers);
    member.camera = std::make_unique<simavr::CameraPart>(*chip, vision_camera());
    vision::CameraRegisters& registers = *member.registers;
    member.camera->set_frame_filter([&registers](std::vector<uint8_t>& frame) { registers.apply(frame); });
    // Black until the first render (the part has no frame of its own).
    member.camera->set_frame(std::vector<uint8_t>(static_cast<std::size_t>(simavr::kStreamLines) * simavr::kStreamBytesPerLine, 0));
    member.chips.push_back(std::move(chip));
  } else {
    member.feed = std::make_unique<vision::RenderFeed>();
    auto chip = std::make_unique<mcu::host::Mcu>(scheduler_, vision_fw_firmware, name, 512, phase);
    vision_fw::camera::set_feed(*chip, member.feed.get());
    chip->attach_twi(member.registers.get());
    member.chips.push_back(std::move(chip));
  }
  member.ids.push_back(kVisionId);
  mcu::host::Chip& chip = *member.chips.back();
  chip.attach(member.bus);
  chip.power_on();
}

void RobotRig::show_camera(const std::vector<uint8_t>& stream, std::size_t k) {
  Member& member = *members_[k];
  if (member.camera) {
    member.camera->set_frame(stream);
    return;
  }
  if (stream.size() != static_cast<std::size_t>(simavr::kStreamLines) * simavr::kStreamBytesPerLine)
    throw std::invalid_argument("show_camera: a stream is 120 x 320 nibbles");
  std::vector<uint8_t> shown = stream;
  member.registers->apply(shown);  // brightness, as the simavr camera part's filter
  member.feed->show(std::move(shown));
}

double RobotRig::vision_frame_s() const {
  if (backend_ != Backend::kSimavr) return 0.0;
  return static_cast<double>(vision_camera().frame_cycles()) / simavr::kCpuHz;
}

RobotRig::Member::Member(Scheduler& scheduler, uint8_t baud) : bus(scheduler), port(scheduler, bus, baud) {}
RobotRig::Member::~Member() = default;

RobotRig::~RobotRig() = default;

mcu::host::Chip* RobotRig::chip(uint8_t id, std::size_t k) {
  const Member& m = *members_[k];
  for (std::size_t i = 0; i < m.ids.size(); ++i)
    if (m.ids[i] == id) return m.chips[i].get();
  return nullptr;
}

}  // namespace host
