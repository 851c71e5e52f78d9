// The kid-size field as the world model knows it (RoboCup Humanoid League
// 2009, the same numbers as host/world/field.hpp): the landmarks whose
// bearings the vision sees and the straight lines. Frame: origin at the
// centre spot, x towards the yellow goal, y left, z up; metres, radians.
// Code, not tables: on the ATmega128 a table of floats would sit in RAM.
#pragma once
#include <stdint.h>

namespace world {

struct Pose2 {
  float x, y, theta;  // m, m, rad in (-pi, pi]
};

struct Point2 {
  float x, y;
};

constexpr float kPi = 3.14159265f;
constexpr float kFieldLength = 6.0f, kFieldWidth = 4.0f;
constexpr float kGoalWidth = 1.5f, kGoalAreaDepth = 0.6f, kGoalAreaWidth = 2.2f;
constexpr float kPoleOffset = 0.3f;  // beyond the touch line, on the centre line
// The posts' centres (10 cm posts outside the 1.5 m mouth): a goal blob's
// outer edges, which the vision sees, are within 5 cm of them.
constexpr float kPostY = kGoalWidth / 2 + 0.05f;

// The angle wrapped into (-pi, pi].
float wrap_angle(float a);

// Landmarks with a known position, each seen as one bearing.
enum Landmark : uint8_t {
  kYellowGoal,        // the centre of the yellow goal's mouth (+x)
  kYellowGoalLeftPost,   // seen from the field: the post at +y
  kYellowGoalRightPost,  // the post at -y
  kBlueGoal,          // the centre of the blue goal's mouth (-x)
  kBlueGoalLeftPost,     // seen from the field: the post at -y
  kBlueGoalRightPost,    // the post at +y
  kPoleYby,           // yellow-blue-yellow from the bottom, at +y
  kPoleByb,           // blue-yellow-blue, at -y
  kLandmarkCount,
};
Point2 landmark_position(uint8_t landmark);

// The straight white lines, each parallel to an axis: `along_x` lines are
// y = offset for x in [from, to]; the others x = offset for y in [from, to].
struct FieldLine {
  bool along_x;
  float offset, from, to;
};
constexpr uint8_t kFieldLineCount = 11;
FieldLine field_line(uint8_t index);

}  // namespace world
