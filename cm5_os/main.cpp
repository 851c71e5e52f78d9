// cm5_os on the CM5 (ATmega128): the bus master under the scheduler
// (thesis 4.1.2, 4.2) and the robot's user interface (4.2.2).
//   control (6): the scan at start-up, then every 10 ms one SYNC_WRITE of
//                every servo's goal (a slow sweep, 412-612, for now)
//   console (5): the serial terminal and the team station on USART1
//                (image/console.cpp)
//   panel (5):   the buttons and LEDs (image/panel.cpp)
//   sensors (4): reads without pause: each servo's present position, the IO
//                board's feet and IMU, the vision module (not on the bus
//                yet: its reads time out and are counted); full bus traffic
//   planner (3): the four CSBP engines every 10 ms (image/robot.cpp)
// Results in the image's Cm5Report (report.hpp), one per CM5.
#include <stdint.h>

#include "bus/link.hpp"
#include "bus/master.hpp"
#include "mcu/hal/system.hpp"
#include "os/event.hpp"
#include "os/scheduler.hpp"
#include "image/robot.hpp"
#include "os_firmware.hpp"
#include "report.hpp"

namespace {

constexpr uint16_t kControlPeriodTicks = 10;  // 10 ms (thesis 4.2: the motion layer's cycle)
constexpr uint16_t kSweepCycles = 200;        // 2 s up and down
constexpr uint8_t kVisionEvery = 50;          // sensor rounds between vision reads

struct App {
  os::Event scanned;
};
App& app() { return mcu::instance<App>(); }
// Read from outside at any time (simavr, a debugger): every write goes to RAM.
volatile Cm5Report& report() { return mcu::instance<Cm5Report>(); }

uint16_t sweep(uint32_t cycle) {
  uint16_t phase = static_cast<uint16_t>(cycle % kSweepCycles);
  uint16_t up = phase < kSweepCycles / 2 ? phase : static_cast<uint16_t>(kSweepCycles - phase);
  return static_cast<uint16_t>(412 + up * 2);
}

void control(void*) {
  volatile Cm5Report& r = report();
  bus::scan(1, 30);
  bus::scan(bus::kIoBoardFactoryId, bus::kIoBoardFactoryId);
  bus::scan(bus::kVisionFactoryId, bus::kVisionFactoryId);
  uint8_t n = bus::device_count();
  for (uint8_t i = 0; i < n && i < kReportDevices; ++i) {
    r.ids[i] = bus::device(i)->id;
    r.models[i] = bus::device(i)->model;
  }
  for (uint8_t i = 0; i < n; ++i)
    if (bus::device(i)->kind == bus::Kind::kServo) bus::write_word(bus::device(i)->id, 24, 1);  // torque on (and LED off)
  r.found = n;
  r.scan_done = 1;
  os::signal(app().scanned);
  uint16_t next = os::ticks();
  for (;;) {
    next = static_cast<uint16_t>(next + kControlPeriodTicks);
    int16_t left = static_cast<int16_t>(next - os::ticks());
    if (left > 0) os::sleep(static_cast<uint16_t>(left));  // at the tick `next`: no drift
    uint16_t goal = sweep(r.cycles);
    for (uint8_t i = 0; i < n; ++i) bus::set_goal(bus::device(i)->id, goal);
    bus::sync_goals();
    bus::set_cycle(static_cast<uint16_t>(next + kControlPeriodTicks));
    r.cycles = r.cycles + 1;
  }
}

void sensors(void*) {
  volatile Cm5Report& r = report();
  os::wait(app().scanned, os::kForever);
  for (uint8_t round = 0;; ++round) {
    for (uint8_t i = 0; i < bus::device_count() && i < kReportDevices; ++i) {
      const bus::Device* d = bus::device(i);
      if (d->kind != bus::Kind::kServo) continue;
      uint16_t position = 0;
      bus::Reply reply = bus::read_word(d->id, 36, position);
      if (reply.result == dxl::Result::kOk) {
        r.reads_ok = r.reads_ok + 1;
        r.position[i] = position;
      } else {
        r.reads_failed = r.reads_failed + 1;
      }
      r.errors[i] = d->error;  // the bits the master passed up
    }
    bus::IoReading io;
    if (bus::read_io(io).result == dxl::Result::kOk) {
      r.io_reads_ok = r.io_reads_ok + 1;
      r.io_foot_contact = io.foot_contact;
      r.io_pitch = io.pitch;
      r.io_roll = io.roll;
    }
    if (round % kVisionEvery == 0) {
      uint8_t regions[4];
      bus::Reply v = bus::read_vision(24, sizeof regions, regions);
      r.vision_result = static_cast<uint8_t>(v.result);
      if (v.result == dxl::Result::kTimeout) r.vision_timeouts = static_cast<uint16_t>(r.vision_timeouts + 1);
      for (uint8_t t = 0; t < 8; ++t) r.stack_used[t] = os::stack_used(t);  // a scan of the paint: not every round
    }
  }
}

void setup() {
  os::init();
  bus::init();
  os::create(&control, nullptr, 6, 448);
  os::create(&sensors, nullptr, 4, 416);
  os::create(&image::console_thread, nullptr, 5, image::kConsoleStackBytes);
  os::create(&image::panel_thread, nullptr, 5, image::kPanelStackBytes);
  os::create(&image::planner_thread, nullptr, 3, image::kPlannerStackBytes);
}

}  // namespace

CM5_FIRMWARE(cm5_os, setup, bus::receive_from_isr)
