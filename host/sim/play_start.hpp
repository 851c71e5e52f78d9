// The attacker scenario's start (robot_sim --controller attacker): where
// the robot and the ball are at kick-off, drawn from --seed unless --start
// and --ball give them.
//   robot: x in [-2.0, -1.0] m (its own half, 1-2 m behind the centre
//          line), y in [-1.0, 1.0] m, facing [-90, 90] deg of the yellow goal
//   ball:  x in [-0.3, 0.8] m, y in [-1.0, 1.0] m (ahead of the robot, on
//          either side of it)
// The robot never starts on top of the ball (at least 0.7 m from it), so
// it must find the ball, walk to it round it and then take it to the goal.
#pragma once
#include <cstdint>

namespace host {

struct PlayStart {
  double robot[3];  // x, y (m), yaw (deg)
  double ball[2];   // x, y (m)
};

PlayStart play_start(uint64_t seed);

}  // namespace host
