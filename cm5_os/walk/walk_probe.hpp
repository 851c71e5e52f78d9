// The walking engine's parts, for a profiler: WalkEngine::step calls
// walk_part_done(part) as each part of the control cycle ends. The default
// (walk_engine.cpp) is a weak empty function; the ATmega128 bench image
// (tests/avr/walk_engine_bench) replaces it with one that reads Timer1, so
// make bench can say where the cycle's time goes.
#pragma once
#include <stdint.h>

namespace walk {

enum class WalkPart : uint8_t {
  kCommand,      // the command ramps, the crouch and the stepping gate
  kStanceAngle,  // the stance angles of both legs and their predictors (7.5)
  kControllers,  // the step exchange (7.5.1) and eqs. 7.28-7.31, 8.3.2, the gyro terms
  kPattern,      // both legs' PIK values at this phase
  kJoints,       // PIK -> the fourteen servo goals (eq. 6.5), the arms
};
constexpr uint8_t kWalkParts = 5;

void walk_part_done(WalkPart part);

}  // namespace walk
