// The CM5's buttons and LEDs as the robot's user interface (thesis 3.2.1:
// "5 buttons and 7 LEDs"; 4.2.2: "a rather simple user interface [...]
// received the commands from the buttons on the CM5 and showed some status
// information using the LEDs"). The buttons do what the serial terminal's
// commands do, so a robot without WLAN can be set up and started by hand:
//
//   button 0  START     the game phase to playing (terminal: start)
//   button 1  STOP      the game phase to stopped (terminal: stop)
//   button 2  ROLE      the next role: none, attacker, defender, goalkeeper
//   button 3  TEAM      the goal we attack, yellow <-> blue (not while playing)
//   button 4  STRATEGY  the next arrangement, 0..2 (not while playing)
//
// A button acts once when pressed, after it has read pressed for
// kDebounceMs (contact bounce is shorter); holding it does nothing more.
//
//   LED 0  alive: blinks at 1 Hz while the panel is sampled
//   LED 1  playing
//   LED 2  team: lit when we attack the blue goal
//   LED 3, 4  the running role (bit 0, bit 1 of its id: off off = none)
//   LED 5  the ball is known
//   LED 6  fallen
//
// The pins are the board's (boards/cm5/board.hpp); this is the logic only,
// a mask in and a mask out.
#pragma once
#include <stdint.h>
#include "cm5_os/csbp/planner.hpp"
#include "cm5_os/world/world_model.hpp"

namespace comm {

enum PanelButton : uint8_t { kButtonStart, kButtonStop, kButtonRole, kButtonTeam, kButtonStrategy, kButtonCount };
enum PanelLed : uint8_t { kLedAlive, kLedPlaying, kLedTeam, kLedRole0, kLedRole1, kLedBall, kLedFallen, kLedCount };
constexpr uint8_t kDebounceMs = 20;

struct Panel {
  uint8_t stable;                    // bit n: button n pressed, debounced
  uint8_t held_ms[kButtonCount];     // how long each has read pressed (saturates)
  uint8_t role;                      // the role the ROLE button last chose
  uint32_t now_ms;
};

void panel_init(Panel& panel);
// One reading of the buttons (bit n: button n pressed) `dt_ms` after the
// last; a button that became pressed acts on the world model and the planner.
// Returns the buttons that acted (bit n).
uint8_t panel_sample(Panel& panel, uint8_t pressed, uint8_t dt_ms, world::WorldModel& world, csbp::Planner& planner);
// The LEDs for the state now (bit n: LED n lit); the role LEDs show the
// role the planner runs.
uint8_t panel_leds(const Panel& panel, const world::WorldModel& world, const csbp::Planner& planner);

}  // namespace comm
