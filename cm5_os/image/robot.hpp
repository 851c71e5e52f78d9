// What the cm5_os image's user-facing threads share (docs/cm5_os.md, "The
// image"): the world model, the CSBP planner with its stand-in walk, the
// team station, and the mutex that guards all of them. One object a CM5
// (mcu::instance), zeroed at reset; robot_init() before os::start().
#pragma once
#include <stdint.h>

#include "cm5_os/comm/console_line.hpp"
#include "cm5_os/comm/panel.hpp"
#include "cm5_os/comm/station.hpp"
#include "cm5_os/csbp/planner.hpp"
#include "cm5_os/csbp/walk_standin.hpp"
#include "cm5_os/os/event.hpp"
#include "cm5_os/os/mutex.hpp"
#include "cm5_os/world/world_model.hpp"
#include "mcu/hal/system.hpp"

namespace image {

constexpr uint8_t kOwnId = 1;                 // the robot's player id (team packets)
constexpr uint16_t kStatusPeriodMs = 500;     // the station's status broadcast
constexpr uint8_t kConsolePollMs = 5;         // the console thread drains USART1's ring
constexpr uint8_t kPanelPeriodMs = 5;         // the panel's sampling (debounce 20 ms: 4 samples)
// The threads' stacks, from the simavr high-water marks with the
// preemption reserve and an interrupt's frames on top (docs/cm5_os.md).
constexpr uint16_t kPlannerStackBytes = 416;
constexpr uint16_t kConsoleStackBytes = 480;  // robot_init at its start; then the terminal's reply (128) and frames
constexpr uint16_t kPanelStackBytes = 128;

struct Robot {
  world::WorldModel world;
  csbp::WalkStandIn walk;
  csbp::Planner planner;
  comm::Station station;
  comm::ConsoleLine console;
  comm::Panel panel;
  os::Mutex mutex;  // world, planner, station, console
  os::Event ready;  // robot_init has run: the panel and the planner wait for it
  bool bridge_heard;  // a valid team packet came in: the status broadcast runs
};

inline Robot& robot() { return mcu::instance<Robot>(); }

// The 16-bit tick extended to milliseconds since start, per caller.
struct Clock {
  uint32_t now_ms;
  uint16_t last_tick;
};
uint32_t clock_now(Clock& clock);

// Run by the console thread first, not by main(): main()'s stack is the
// RAM left above the static data (under 100 bytes), too little for the
// world model's and the planner's set-up. Signals `ready` twice.
void robot_init();
// The threads (each created after os::init, before os::start).
void planner_thread(void*);
void console_thread(void*);
void panel_thread(void*);

}  // namespace image
