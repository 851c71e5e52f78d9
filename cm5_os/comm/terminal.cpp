#include "terminal.hpp"

#include "cm5_os/csbp/keyframe.hpp"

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
  void put(const char* s) {
    while (*s) put(*s++);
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

bool same(const char* a, const char* b, uint8_t length) {
  for (uint8_t i = 0; i < length; ++i)
    if (a[i] != b[i]) return false;
  return b[length] == 0;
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

bool fail(Reply& r, const char* what) {
  r.put("error: ");
  r.put(what);
  r.end();
  return false;
}

void status(Terminal& t, Reply& r) {
  const csbp::Planner& p = *t.planner;
  r.put("role ");
  r.put(csbp::role_name(csbp::role_status(p.role).scenario));
  r.put(" behaviour ");
  r.put(csbp::behaviour_name(csbp::behaviour_status(p.behaviour).scenario));
  r.put(" motion ");
  r.put(csbp::motion_name(csbp::motion_status(p.motion).scenario));
  r.put(" pose ");
  r.put_int(milli(t.world->pose.mean.x));
  r.put(' ');
  r.put_int(milli(t.world->pose.mean.y));
  r.put(' ');
  r.put_int(milli(t.world->pose.mean.theta));
  if (t.world->ball.known) {
    r.put(" ball ");
    r.put_int(milli(t.world->ball.field.x));
    r.put(' ');
    r.put_int(milli(t.world->ball.field.y));
  } else {
    r.put(" ball none");
  }
  r.end();
}

}  // namespace

bool terminal_command(Terminal& t, const char* line, char* reply) {
  Reply r{reply, 0};
  reply[0] = 0;
  const Words w = split(line);
  if (w.count == 0) return fail(r, "empty line (help lists the commands)");
  if (w.too_many) return fail(r, "too many words");
  const char* cmd = w.word[0];
  const uint8_t n = w.length[0];
  const bool has_arg = w.count == 2;
  const int32_t arg = has_arg ? number(w.word[1], w.length[1]) : -1;

  if (same(cmd, "help", n) && !has_arg) {
    r.put("status start stop ready team <0|1> strategy <0..2> role <name> rec <ms> help");
    r.end();
    return true;
  }
  if (same(cmd, "status", n) && !has_arg) {
    status(t, r);
    return true;
  }
  const world::GamePhase phases[] = {world::GamePhase::kPlaying, world::GamePhase::kStopped, world::GamePhase::kReady};
  const char* phase_names[] = {"start", "stop", "ready"};
  for (uint8_t i = 0; i < 3; ++i)
    if (same(cmd, phase_names[i], n)) {
      if (has_arg) return fail(r, "this command takes no argument");
      t.world->game.phase = phases[i];
      r.put("ok");
      r.end();
      return true;
    }
  if (same(cmd, "team", n)) {
    if (arg < 0 || arg > 1) return fail(r, "team takes 0 or 1");
    t.world->game.team = static_cast<uint8_t>(arg);
    r.put("ok");
    r.end();
    return true;
  }
  if (same(cmd, "strategy", n)) {
    if (arg < 0 || arg >= csbp::kStrategyCount) return fail(r, "strategy takes 0 (balanced), 1 (offensive) or 2 (defensive)");
    t.world->game.strategy = static_cast<uint8_t>(arg);
    r.put("ok");
    r.end();
    return true;
  }
  if (same(cmd, "role", n)) {
    if (!has_arg) return fail(r, "role takes a name: none attacker defender goalkeeper");
    const char* names[] = {"none", "attacker", "defender", "goalkeeper"};
    for (uint8_t id = 0; id < csbp::kRoleCount; ++id)
      if (same(w.word[1], names[id], w.length[1])) {
        csbp::switch_role(t.planner->role, id);
        r.put("ok");
        r.end();
        return true;
      }
    return fail(r, "no such role (none attacker defender goalkeeper)");
  }
  if (same(cmd, "rec", n)) {
    if (arg < 1 || arg > 60000) return fail(r, "rec takes the frame's duration in ms, 1..60000");
    uint16_t positions[csbp::kMotionJoints];
    if (!t.read_positions || !t.read_positions(t.context, positions)) return fail(r, "the bus did not answer");
    csbp::Keyframe frame;
    csbp::keyframe_record(frame, static_cast<uint16_t>(arg), positions);
    char line_out[csbp::kKeyframeLineBytes];
    csbp::keyframe_format(frame, line_out);
    r.put(line_out);
    return true;
  }
  return fail(r, "unknown command (help lists them)");
}

}  // namespace comm
