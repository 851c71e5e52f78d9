#include "keyframe.hpp"

#include "mcu/hal/system.hpp"

namespace csbp {

uint32_t clip_duration_ms(const Clip& clip) {
  uint32_t total = 0;
  for (uint8_t i = 0; i < clip.count; ++i) total += mcu::flash_read(&clip.frames[i].duration_ms);
  return total;
}

void player_start(Player& player, const uint16_t* current_goals) {
  player.frame = 0;
  player.frame_elapsed_ms = 0;
  for (uint8_t j = 0; j < kMotionJoints; ++j) player.from[j] = current_goals[j];
}

bool player_step(Player& player, const Clip& clip, uint16_t dt_ms, uint16_t* goals) {
  if (player.frame >= clip.count) return false;
  player.frame_elapsed_ms = static_cast<uint16_t>(player.frame_elapsed_ms + dt_ms);
  // Frames whose time has passed are reached: they become the next start.
  for (;;) {
    const uint16_t duration = mcu::flash_read(&clip.frames[player.frame].duration_ms);
    if (player.frame_elapsed_ms < duration) break;
    for (uint8_t j = 0; j < kMotionJoints; ++j) {
      const uint16_t target = mcu::flash_read(&clip.frames[player.frame].goal[j]);
      if (target != kKeepJoint) player.from[j] = target;
      goals[j] = player.from[j];
    }
    player.frame_elapsed_ms = static_cast<uint16_t>(player.frame_elapsed_ms - duration);
    if (++player.frame >= clip.count) return false;
  }
  const uint16_t duration = mcu::flash_read(&clip.frames[player.frame].duration_ms);
  for (uint8_t j = 0; j < kMotionJoints; ++j) {
    const uint16_t target = mcu::flash_read(&clip.frames[player.frame].goal[j]);
    const int32_t from = player.from[j];
    const int32_t to = target == kKeepJoint ? from : target;
    goals[j] = static_cast<uint16_t>(from + (to - from) * static_cast<int32_t>(player.frame_elapsed_ms) / duration);
  }
  return true;
}

uint8_t player_progress(const Player& player, const Clip& clip) {
  const uint32_t total = clip_duration_ms(clip);
  if (total == 0 || player.frame >= clip.count) return 100;
  uint32_t done = player.frame_elapsed_ms;
  for (uint8_t i = 0; i < player.frame; ++i) done += mcu::flash_read(&clip.frames[i].duration_ms);
  return static_cast<uint8_t>(done * 100 / total);
}

void keyframe_record(Keyframe& frame, uint16_t duration_ms, const uint16_t* present_positions) {
  frame.duration_ms = duration_ms;
  for (uint8_t j = 0; j < kMotionJoints; ++j)
    frame.goal[j] = present_positions[j] <= kMaxGoal ? present_positions[j] : kKeepJoint;
}

const char* parse_error_name(ParseError error) {
  switch (error) {
    case ParseError::kNone: return "none";
    case ParseError::kNotAKeyframe: return "not a keyframe line (K ...)";
    case ParseError::kBadNumber: return "not a number";
    case ParseError::kOutOfRange: return "a goal above 1023 or a duration of 0";
    case ParseError::kTooFewJoints: return "too few joints";
    case ParseError::kTooManyJoints: return "too many joints";
    default: return "?";
  }
}

namespace {

char* put_number(char* p, uint16_t value) {
  char digits[5];
  uint8_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10);
    value = static_cast<uint16_t>(value / 10);
  } while (value);
  while (n) *p++ = digits[--n];
  return p;
}

const char* skip_spaces(const char* p) {
  while (*p == ' ' || *p == '\t') ++p;
  return p;
}

}  // namespace

uint8_t keyframe_format(const Keyframe& frame, char* out) {
  char* p = out;
  *p++ = 'K';
  *p++ = ' ';
  p = put_number(p, frame.duration_ms);
  for (uint8_t j = 0; j < kMotionJoints; ++j) {
    *p++ = ' ';
    if (frame.goal[j] == kKeepJoint) *p++ = '-';
    else p = put_number(p, frame.goal[j]);
  }
  *p++ = '\n';
  *p = 0;
  return static_cast<uint8_t>(p - out);
}

ParseError keyframe_parse(const char* line, Keyframe& frame) {
  const char* p = skip_spaces(line);
  if (*p++ != 'K' || (*p != ' ' && *p != '\t')) return ParseError::kNotAKeyframe;
  Keyframe parsed;
  for (uint8_t field = 0; field <= kMotionJoints; ++field) {
    p = skip_spaces(p);
    if (*p == 0 || *p == '\n' || *p == '\r') return ParseError::kTooFewJoints;
    uint16_t value;
    if (*p == '-' && field > 0) {
      value = kKeepJoint;
      ++p;
    } else {
      if (*p < '0' || *p > '9') return ParseError::kBadNumber;
      uint32_t v = 0;
      while (*p >= '0' && *p <= '9') {
        v = v * 10 + static_cast<uint32_t>(*p++ - '0');
        if (v > 60000) return ParseError::kOutOfRange;
      }
      if (field == 0 ? v == 0 : v > kMaxGoal) return ParseError::kOutOfRange;
      value = static_cast<uint16_t>(v);
    }
    if (*p != 0 && *p != ' ' && *p != '\t' && *p != '\n' && *p != '\r') return ParseError::kBadNumber;
    if (field == 0) parsed.duration_ms = value;
    else parsed.goal[field - 1] = value;
  }
  p = skip_spaces(p);
  if (*p != 0 && *p != '\n' && *p != '\r') return ParseError::kTooManyJoints;
  frame = parsed;
  return ParseError::kNone;
}

}  // namespace csbp
