// A stand-in for the walking engine until it plugs in (branch `walk`): it
// walks at the commanded velocity in steps of step_ms, changing speed by
// at most a step's acceleration, and reports each step's displacement as
// the real engine's odometry will. No joints: the Motion layer's walking
// interface, nothing more.
#pragma once
#include <stdint.h>
#include "walk_interface.hpp"

namespace csbp {

struct WalkStandIn {
  WalkVelocity commanded, current;
  uint16_t step_ms;        // 250: two steps a second a leg
  uint16_t phase_ms;       // into the current step
  float max_dv;            // m/s (and rad/s) of change a step
  world::Odometry step;    // the step in progress
  world::Odometry done;    // the last finished one, until taken
  bool done_ready;
  uint16_t steps;
};

void standin_init(WalkStandIn& walk);
WalkInterface standin_interface(WalkStandIn& walk);

}  // namespace csbp
