#include "field_map.hpp"

namespace world {

float wrap_angle(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

Point2 landmark_position(uint8_t landmark) {
  const float gx = kFieldLength / 2, post = kPostY, pole = kFieldWidth / 2 + kPoleOffset;
  switch (landmark) {
    case kYellowGoal: return {gx, 0};
    case kYellowGoalLeftPost: return {gx, post};
    case kYellowGoalRightPost: return {gx, -post};
    case kBlueGoal: return {-gx, 0};
    case kBlueGoalLeftPost: return {-gx, -post};
    case kBlueGoalRightPost: return {-gx, post};
    case kPoleYby: return {0, pole};
    default: return {0, -pole};  // kPoleByb
  }
}

FieldLine field_line(uint8_t index) {
  const float hx = kFieldLength / 2, hy = kFieldWidth / 2, ga = kGoalAreaWidth / 2, gd = hx - kGoalAreaDepth;
  switch (index) {
    case 0: return {true, hy, -hx, hx};     // touch lines
    case 1: return {true, -hy, -hx, hx};
    case 2: return {false, hx, -hy, hy};    // goal lines
    case 3: return {false, -hx, -hy, hy};
    case 4: return {false, 0, -hy, hy};     // centre line
    case 5: return {false, gd, -ga, ga};    // goal area front lines
    case 6: return {false, -gd, -ga, ga};
    case 7: return {true, ga, gd, hx};      // goal area side lines
    case 8: return {true, -ga, gd, hx};
    case 9: return {true, ga, -hx, -gd};
    default: return {true, -ga, -hx, -gd};  // 10
  }
}

}  // namespace world
