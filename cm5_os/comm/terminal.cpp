#include "terminal.hpp"

#include "cm5_os/csbp/keyframe.hpp"
#include "mcu/hal/system.hpp"

// Every text of the terminal is in flash (MCU_FLASH_STRING, MCU_FLASH
// tables): on the ATmega128 a string literal would otherwise be copied to
// RAM at reset.
#define FLASH_TEXT(s) MCU_FLASH_STRING(s)

namespace comm {

namespace {

// A bounded writer into the reply.
struct Reply {
  char* out;
  uint8_t used;
  void put(char c) {
    if (used + 2 < kTerminalReplyBytes) out[used++] = c;
    out[used] = 0;
  }
  void put(const char* s) {  // a string in RAM (a keyframe line)
    while (*s) put(*s++);
  }
  void put(mcu::FlashString s) {
    for (const char* p = s.chars;; ++p) {
      const char c = mcu::flash_read(p);
      if (c == 0) break;
      put(c);
    }
  }
  void put_int(int32_t v) {
    if (v < 0) {
      put('-');
      v = -v;
    }
    char digits[10];
    uint8_t n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v);
    while (n) put(digits[--n]);
  }
  void end() { put('\n'); }
};

int32_t milli(float v) { return static_cast<int32_t>(v * 1000.0f + (v < 0 ? -0.5f : 0.5f)); }

// The word `a` (length bytes) is the flash string `b`.
bool same(const char* a, mcu::FlashString b, uint8_t length) {
  for (uint8_t i = 0; i < length; ++i)
    if (a[i] != mcu::flash_read(&b.chars[i])) return false;
  return mcu::flash_read(&b.chars[length]) == 0;
}

// The names csbp/ids.cpp gives the scenarios, here in flash
// (terminal_test checks that the two agree).
const char kRoleNames[][11] MCU_FLASH = {"None", "Attacker", "Defender", "GoalKeeper"};
const char kBehaviourNames[][14] MCU_FLASH = {"Stand", "SearchBall", "GoToBall", "Dribble",
                                              "Kick", "BlockOpponent", "GoToPosition", "StandUp"};
const char kMotionNames[][14] MCU_FLASH = {"Stand",       "Walk",        "KickLeft",     "KickRight",    "StandUpFront",
                                           "StandUpBack", "DiveLeft",    "DiveRight",    "RollOverLeft", "RollOverRight"};
// The words `role` takes: csbp::RoleId order.
const char kRoleWords[][11] MCU_FLASH = {"none", "attacker", "defender", "goalkeeper"};
// start, stop, ready and the phase each sets.
const char kPhaseWords[][6] MCU_FLASH = {"start", "stop", "ready"};
const world::GamePhase kPhases[] = {world::GamePhase::kPlaying, world::GamePhase::kStopped, world::GamePhase::kReady};

static_assert(sizeof kRoleNames / sizeof kRoleNames[0] == csbp::kRoleCount, "a name a role");
static_assert(sizeof kRoleWords / sizeof kRoleWords[0] == csbp::kRoleCount, "a word a role");
static_assert(sizeof kBehaviourNames / sizeof kBehaviourNames[0] == csbp::kBehaviourCount, "a name a behaviour");
static_assert(sizeof kMotionNames / sizeof kMotionNames[0] == csbp::kMotionCount, "a name a motion");

const char kUnknownName[] MCU_FLASH = "?";

template <unsigned N, unsigned W>
mcu::FlashString name_of(const char (&names)[N][W], uint8_t id) {
  return mcu::FlashString{id < N ? names[id] : kUnknownName};
}

// The line's words: pointers and lengths, at most two.
struct Words {
  const char* word[2];
  uint8_t length[2];
  uint8_t count;
  bool too_many;
};

Words split(const char* line) {
  Words w{};
  const char* p = line;
  for (;;) {
    while (*p == ' ' || *p == '\t') ++p;
    if (*p == 0 || *p == '\n' || *p == '\r') break;
    if (w.count == 2) {
      w.too_many = true;
      break;
    }
    w.word[w.count] = p;
    while (*p && *p != ' ' && *p != '\t' && *p != '\n' && *p != '\r') ++p;
    w.length[w.count] = static_cast<uint8_t>(p - w.word[w.count]);
    ++w.count;
  }
  return w;
}

// A small unsigned number, or -1.
int32_t number(const char* s, uint8_t length) {
  if (length == 0 || length > 5) return -1;
  int32_t v = 0;
  for (uint8_t i = 0; i < length; ++i) {
    if (s[i] < '0' || s[i] > '9') return -1;
    v = v * 10 + (s[i] - '0');
  }
  return v;
}

bool fail(Reply& r, mcu::FlashString what) {
  r.put(FLASH_TEXT("error: "));
  r.put(what);
  r.end();
  return false;
}

void status(Terminal& t, Reply& r) {
  const csbp::Planner& p = *t.planner;
  r.put(FLASH_TEXT("role "));
  r.put(name_of(kRoleNames, csbp::role_status(p.role).scenario));
  r.put(FLASH_TEXT(" behaviour "));
  r.put(name_of(kBehaviourNames, csbp::behaviour_status(p.behaviour).scenario));
  r.put(FLASH_TEXT(" motion "));
  r.put(name_of(kMotionNames, csbp::motion_status(p.motion).scenario));
  r.put(FLASH_TEXT(" pose "));
  r.put_int(milli(t.world->pose.mean.x));
  r.put(' ');
  r.put_int(milli(t.world->pose.mean.y));
  r.put(' ');
  r.put_int(milli(t.world->pose.mean.theta));
  if (t.world->ball.known) {
    r.put(FLASH_TEXT(" ball "));
    r.put_int(milli(t.world->ball.field.x));
    r.put(' ');
    r.put_int(milli(t.world->ball.field.y));
  } else {
    r.put(FLASH_TEXT(" ball none"));
  }
  r.end();
}

// `rec`: its 200 bytes of buffers only on the stack while it runs (the
// CM5's console thread has room for the other commands).
__attribute__((noinline)) bool record(Terminal& t, Reply& r, uint16_t ms) {
  uint16_t positions[csbp::kMotionJoints];
  if (!t.read_positions(t.context, positions)) return fail(r, FLASH_TEXT("the bus did not answer"));
  csbp::Keyframe frame;
  csbp::keyframe_record(frame, ms, positions);
  char line_out[csbp::kKeyframeLineBytes];
  csbp::keyframe_format(frame, line_out);
  r.put(line_out);
  return true;
}

}  // namespace

bool terminal_command(Terminal& t, const char* line, char* reply) {
  Reply r{reply, 0};
  reply[0] = 0;
  const Words w = split(line);
  if (w.count == 0) return fail(r, FLASH_TEXT("empty line (help lists the commands)"));
  if (w.too_many) return fail(r, FLASH_TEXT("too many words"));
  const char* cmd = w.word[0];
  const uint8_t n = w.length[0];
  const bool has_arg = w.count == 2;
  const int32_t arg = has_arg ? number(w.word[1], w.length[1]) : -1;

  if (same(cmd, FLASH_TEXT("help"), n) && !has_arg) {
    r.put(FLASH_TEXT("status start stop ready team <0|1> strategy <0..2> role <name> rec <ms> help"));
    r.end();
    return true;
  }
  if (same(cmd, FLASH_TEXT("status"), n) && !has_arg) {
    status(t, r);
    return true;
  }
  for (uint8_t i = 0; i < 3; ++i)
    if (same(cmd, mcu::FlashString{kPhaseWords[i]}, n)) {
      if (has_arg) return fail(r, FLASH_TEXT("this command takes no argument"));
      t.world->game.phase = kPhases[i];
      r.put(FLASH_TEXT("ok"));
      r.end();
      return true;
    }
  if (same(cmd, FLASH_TEXT("team"), n)) {
    if (arg < 0 || arg > 1) return fail(r, FLASH_TEXT("team takes 0 or 1"));
    t.world->game.team = static_cast<uint8_t>(arg);
    r.put(FLASH_TEXT("ok"));
    r.end();
    return true;
  }
  if (same(cmd, FLASH_TEXT("strategy"), n)) {
    if (arg < 0 || arg >= csbp::kStrategyCount) return fail(r, FLASH_TEXT("strategy takes 0 (balanced), 1 (offensive) or 2 (defensive)"));
    t.world->game.strategy = static_cast<uint8_t>(arg);
    r.put(FLASH_TEXT("ok"));
    r.end();
    return true;
  }
  if (same(cmd, FLASH_TEXT("role"), n)) {
    if (!has_arg) return fail(r, FLASH_TEXT("role takes a name: none attacker defender goalkeeper"));
    for (uint8_t id = 0; id < csbp::kRoleCount; ++id)
      if (same(w.word[1], mcu::FlashString{kRoleWords[id]}, w.length[1])) {
        csbp::switch_role(t.planner->role, id);
        r.put(FLASH_TEXT("ok"));
        r.end();
        return true;
      }
    return fail(r, FLASH_TEXT("no such role (none attacker defender goalkeeper)"));
  }
  if (same(cmd, FLASH_TEXT("rec"), n)) {
    if (arg < 1 || arg > 60000) return fail(r, FLASH_TEXT("rec takes the frame's duration in ms, 1..60000"));
    if (!t.read_positions) return fail(r, FLASH_TEXT("no bus to record from here"));
    return record(t, r, static_cast<uint16_t>(arg));
  }
  return fail(r, FLASH_TEXT("unknown command (help lists them)"));
}

}  // namespace comm
