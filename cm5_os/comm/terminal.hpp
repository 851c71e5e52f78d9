// The serial terminal (thesis 4.2.2: the 2007 robot was "set up manually
// for starting a game [...] a rather simple user interface [...] showed
// some status information using the LEDs and a serial terminal
// connection"): one command a line, one answer a line. The commands:
//
//   status                 role, behaviour, motion, pose (mm, mrad), ball
//   start | stop | ready   the game phase, as the server's packets set it
//   team 0|1               which goal we attack (0: the yellow, +x)
//   strategy <0..2>        the arrangement (csbp::StrategyId)
//   role <name>            switch the role by hand (none, attacker, defender, goalkeeper)
//   rec <ms>               a keyframe from the positions read over the bus,
//                          as its "K ..." line (csbp/keyframe.hpp)
//   help
//
// A bad line gets "error: ..." naming what was wrong, and changes nothing.
#pragma once
#include <stdint.h>
#include "cm5_os/csbp/planner.hpp"
#include "cm5_os/world/world_model.hpp"

namespace comm {

constexpr uint8_t kTerminalReplyBytes = 128;  // a keyframe line fits

struct Terminal {
  world::WorldModel* world;
  csbp::Planner* planner;
  // Reads every joint's present position over the bus (torque off first);
  // 0xFFFF for a servo that did not answer. False if the bus is busy.
  bool (*read_positions)(void* context, uint16_t* positions);
  void* context;
};

// Runs one command line; the answer (ending in '\n') goes to reply, which
// holds kTerminalReplyBytes. Returns false for a bad line.
bool terminal_command(Terminal& terminal, const char* line, char* reply);

}  // namespace comm
