// robot_sim --world field --pty: the robot on the field with no master of
// ours on its bus: a pseudo-terminal takes the master's place, as a
// USB2Dynamixel cabled to the robot's bus instead of the CM5. A program on
// the PC (DynamixelSDK, pypot, the dxl tool, one's own walking code) then
// drives the simulated robot's servos and reads its IO boards, at the wall
// clock's pace. With no client the robot stands with its torque off and
// falls, as a real one would.
#pragma once
#include "host/sim/options.hpp"

namespace host {

// Returns the process exit code (0 ok, 1 a failure, its message on stderr).
int run_robot_pty(const Options& options);

}  // namespace host
