// Static motions (thesis 4.2.3: "pre-programmed movements which run
// independently from the outside world feedback"): stand up from the front
// and the back, kick left and right, the goal keeper's dive. A motion is a
// list of keyframes: every joint's goal position in Dynamixel units
// (0..1023 over 300 degrees, 512 straight) and the time to reach it from
// the frame before; the player interpolates linearly and writes the goals
// each control cycle (the bus master's sync write on the CM5).
//
// Keyframes are recorded from a robot posed by hand: torque off, the
// present positions read over the bus, one line "K <ms> <goal 1> ... <goal
// 22>" a frame printed on the serial terminal (keyframe_format) and read
// back by keyframe_parse (the PC keeps the lines; docs/csbp.md).
#pragma once
#include <stdint.h>

namespace csbp {

// The 2009 robot's servo ids 1..22 (host/world/robot_model: legs 1-14 with
// the double knee, arms 15-20, neck 21-22); slot i drives id i + 1. The
// 2007 Bioloid's 18 use the first 18 slots.
constexpr uint8_t kMotionJoints = 22;
constexpr uint16_t kKeepJoint = 0xFFFF;  // this frame leaves the joint where it is
constexpr uint16_t kMaxGoal = 1023;

struct Keyframe {
  uint16_t duration_ms;  // from the previous frame (or the start) to this one
  uint16_t goal[kMotionJoints];
};

struct Clip {
  const Keyframe* frames;  // in flash (MCU_FLASH)
  uint8_t count;
};

// The built-in clip of a static motion (csbp::MotionId); count 0 for the
// motions that are not static.
Clip motion_clip(uint8_t motion);
uint32_t clip_duration_ms(const Clip& clip);

// Plays a clip from the goals the joints had when it started.
struct Player {
  uint8_t frame;
  uint16_t frame_elapsed_ms;
  uint16_t from[kMotionJoints];
};

void player_start(Player& player, const uint16_t* current_goals);
// Advances by dt_ms and writes every joint's goal; false once the last
// frame has been reached (its goals written).
bool player_step(Player& player, const Clip& clip, uint16_t dt_ms, uint16_t* goals);
uint8_t player_progress(const Player& player, const Clip& clip);

// A frame from positions read over the bus (kKeepJoint for a servo that did
// not answer).
void keyframe_record(Keyframe& frame, uint16_t duration_ms, const uint16_t* present_positions);

enum class ParseError : uint8_t { kNone, kNotAKeyframe, kBadNumber, kOutOfRange, kTooFewJoints, kTooManyJoints };
const char* parse_error_name(ParseError error);
// "K 400 512 530 ... \n": the duration then kMotionJoints goals, '-' for
// kKeepJoint. out needs kKeyframeLineBytes.
constexpr uint8_t kKeyframeLineBytes = 2 + 6 + kMotionJoints * 5 + 2;
uint8_t keyframe_format(const Keyframe& frame, char* out);
// Nothing is written to `frame` unless the line is whole and valid.
ParseError keyframe_parse(const char* line, Keyframe& frame);

}  // namespace csbp
