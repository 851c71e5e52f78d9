// motion_edit: the static-motion editor (thesis 4.2.3). Pose the robot by
// hand with its torque off, record a keyframe of every servo's present
// position, play the frames back, edit the file, and export it as a clip
// for cm5_os/csbp/motions.cpp. The file is cm5_os's keyframe lines
// (tools/motion_file.hpp); the bus goes through the family's master core
// over a serial adapter or robot_sim --pty's pseudo-terminal, as tools/dxl.
//
//   motion_edit --port P [--baud B] limp [IDS]
//   motion_edit --port P capture FILE [--ids IDS] [--time MS]
//   motion_edit --port P play FILE [--speed X] [--period MS]
//   motion_edit show FILE | delete FILE N | export FILE --c-array NAME [--out F]
//
// Exit status: 0 done, 1 a servo did not answer (named; the file is left
// as it was), 2 bad arguments, a bad file (with its line) or no port.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "servo_fw/control_table.hpp"
#include "tools/bus_tool.hpp"
#include "tools/motion_file.hpp"

namespace {

using tool::kExitDevice;
using tool::kExitOk;
using tool::kExitUsage;
namespace reg = servo_fw::reg;

int usage(const std::string& why) {
  if (!why.empty()) std::fprintf(stderr, "motion_edit: %s\n", why.c_str());
  std::fprintf(stderr,
               "usage: motion_edit [--port DEVICE] [--baud BPS] [--timeout MS] [--retries N] COMMAND\n"
               "  limp [IDS]                      torque off (IDS, or every servo of 1-22 that answers)\n"
               "  capture FILE [--ids IDS] [--time MS]\n"
               "                                  append a keyframe of the present positions (IDS default\n"
               "                                  1-22, MS from the previous frame, default 1000)\n"
               "  play FILE [--speed X] [--period MS]\n"
               "                                  torque on, interpolate the frames, SYNC_WRITE the goals\n"
               "                                  every MS (default 10); X scales time (default 1)\n"
               "  show FILE                       the frames as a table\n"
               "  delete FILE N                   remove frame N (1 is the first)\n"
               "  export FILE --c-array NAME [--out F]\n"
               "                                  a const csbp::Keyframe NAME[] for cm5_os/csbp/motions.cpp\n"
               "IDS: 1-22, 1,3,5-7. limp, capture and play need --port (a USB2Dynamixel or robot_sim\n"
               "--pty's /dev/pts/N). FILE: lines 'K <ms> <goal of id 1> ... <goal of id 22>', '-' keeps\n"
               "a joint, '#' comments (docs/tools.md).\n");
  return kExitUsage;
}

// A bad file or an unwritable one: the reason alone, exit 2.
int fail(const std::string& why) {
  std::fprintf(stderr, "motion_edit: %s\n", why.c_str());
  return kExitUsage;
}

// "1-6,9" into ids (each 1..kMotionJoints, slot id - 1); false when malformed.
bool parse_ids(const std::string& text, std::vector<uint8_t>& ids) {
  ids.clear();
  std::vector<bool> seen(csbp::kMotionJoints + 1, false);
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t comma = text.find(',', at);
    if (comma == std::string::npos) comma = text.size();
    const std::string part = text.substr(at, comma - at);
    const std::size_t dash = part.find('-');
    long first = 0, last = 0;
    if (dash == std::string::npos) {
      if (!tool::number(part.c_str(), 1, csbp::kMotionJoints, first)) return false;
      last = first;
    } else if (!tool::number(part.substr(0, dash).c_str(), 1, csbp::kMotionJoints, first) ||
               !tool::number(part.substr(dash + 1).c_str(), 1, csbp::kMotionJoints, last) || first > last) {
      return false;
    }
    for (long id = first; id <= last; ++id)
      if (!seen[id]) {
        seen[id] = true;
        ids.push_back(static_cast<uint8_t>(id));
      }
    at = comma + 1;
  }
  return !ids.empty();
}

std::vector<uint8_t> all_ids() {
  std::vector<uint8_t> ids;
  for (uint8_t id = 1; id <= csbp::kMotionJoints; ++id) ids.push_back(id);
  return ids;
}

// "id 3, 7: no answer (timeout)" from the ids that failed and why.
std::string failed_text(const std::vector<uint8_t>& ids, const std::string& why) {
  std::string text = ids.size() == 1 ? "id " : "ids ";
  for (std::size_t i = 0; i < ids.size(); ++i) text += (i ? ", " : "") + std::to_string(ids[i]);
  return text + ": " + why;
}

// The command line, checked whole before a file or the port is touched.
struct Command {
  tool::PortOptions port;
  std::string verb, file, c_array, out;
  std::vector<uint8_t> ids;
  bool ids_given = false;
  long frame_ms = 1000;
  double speed = 1.0;
  long period_ms = 10;
  long frame_number = 0;  // delete's N
};

std::string parse_command_line(int argc, char** argv, Command& c) {
  std::vector<std::string> words;
  std::vector<std::string> verb_options;  // checked against the verb below
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    auto take = [&](long min, long max, long& out) {
      ++i;
      return tool::number(v, min, max, out);
    };
    if (a == "--ids" || a == "--time" || a == "--period" || a == "--speed" || a == "--c-array" || a == "--out")
      verb_options.push_back(a);
    if (a == "--port" || a == "-p") {
      if (!v) return "--port needs a device";
      c.port.port = argv[++i];
    } else if (a == "--baud" || a == "-b") {
      if (!take(1, 100000000, c.port.baud)) return "--baud needs a rate in bps";
    } else if (a == "--timeout") {
      if (!take(1, 10000, c.port.timeout_ms)) return "--timeout needs milliseconds, 1-10000";
    } else if (a == "--retries") {
      if (!take(0, 10, c.port.retries)) return "--retries needs 0-10";
    } else if (a == "--ids") {
      ++i;
      if (!v || !parse_ids(v, c.ids)) return "--ids needs IDs 1-22 like 1-20 or 1,3,5-7";
      c.ids_given = true;
    } else if (a == "--time") {
      if (!take(1, 60000, c.frame_ms)) return "--time needs milliseconds, 1-60000";
    } else if (a == "--period") {
      if (!take(1, 1000, c.period_ms)) return "--period needs milliseconds, 1-1000";
    } else if (a == "--speed") {
      ++i;
      char* end = nullptr;
      c.speed = v ? std::strtod(v, &end) : 0;
      if (!v || *end != '\0' || !(c.speed >= 0.05 && c.speed <= 20)) return "--speed needs a factor, 0.05-20";
    } else if (a == "--c-array") {
      if (!v || !motion::is_identifier(v)) return "--c-array needs a C++ identifier";
      c.c_array = argv[++i];
    } else if (a == "--out") {
      if (!v) return "--out needs a file";
      c.out = argv[++i];
    } else if (a.size() > 1 && a[0] == '-') {
      return "unknown option " + a;
    } else {
      words.push_back(a);
    }
  }
  if (words.empty()) return "no command given";
  c.verb = words[0];
  const std::size_t n = words.size() - 1;
  const std::string& v = c.verb;
  if (v == "limp") {
    if (n > 1 || (n == 1 && !parse_ids(words[1], c.ids))) return "limp takes IDS (1-22, e.g. 1-6,9) or nothing";
    c.ids_given = n == 1;
  } else if (v == "capture" || v == "play" || v == "show" || v == "export") {
    if (n != 1) return v + " takes one FILE";
  } else if (v == "delete") {
    if (n != 2 || !tool::number(words[2].c_str(), 1, static_cast<long>(motion::kMaxFrames), c.frame_number))
      return "delete takes FILE N, N the frame (1 is the first)";
  } else {
    return "unknown command " + v;
  }
  if (n >= 1) c.file = words[1];
  for (const std::string& o : verb_options) {
    const bool fits = (v == "capture" && (o == "--ids" || o == "--time")) ||
                      (v == "play" && (o == "--speed" || o == "--period")) ||
                      (v == "export" && (o == "--c-array" || o == "--out"));
    if (!fits) return o + " is not an option of " + v;
  }
  if (v == "export" && c.c_array.empty()) return "export needs --c-array NAME";
  if ((v == "limp" || v == "capture" || v == "play") && c.port.port.empty()) return v + " needs --port";
  if (!c.ids_given) c.ids = all_ids();
  return "";
}

bool open(const Command& c, host::SerialPort& port, host::PortMaster& master) {
  std::string error;
  if (tool::open_port(c.port, port, master, error)) return true;
  std::fprintf(stderr, "motion_edit: %s\n", error.c_str());
  return false;
}

int cmd_limp(const Command& c) {
  host::SerialPort port;
  host::PortMaster master(port);
  if (!open(c, port, master)) return kExitUsage;
  std::vector<uint8_t> limp, silent;
  for (uint8_t id : c.ids) {
    const dxl::Result r = master.write_byte(id, reg::torque_enable, 0);
    (r == dxl::Result::kOk ? limp : silent).push_back(id);
  }
  if (!limp.empty()) std::printf("%s\n", failed_text(limp, "torque off").c_str());
  // Without IDS a smaller robot (the Bioloid's 18) is no error; a named servo that is silent is.
  if (!silent.empty() && (c.ids_given || limp.empty())) {
    std::fprintf(stderr, "motion_edit: %s\n", failed_text(silent, "no answer (timeout)").c_str());
    return kExitDevice;
  }
  return kExitOk;
}

int cmd_capture(const Command& c) {
  motion::File file;
  std::string error;
  if (!motion::load(c.file, file, error, /*missing_is_empty=*/true)) return fail(error);
  if (file.frames.size() >= motion::kMaxFrames) return fail(c.file + ": has " + std::to_string(motion::kMaxFrames) + " frames already");
  host::SerialPort port;
  host::PortMaster master(port);
  if (!open(c, port, master)) return kExitUsage;
  uint16_t present[csbp::kMotionJoints];
  for (uint16_t& p : present) p = csbp::kKeepJoint;
  std::vector<uint8_t> silent;
  dxl::Result why = dxl::Result::kOk;
  for (uint8_t id : c.ids) {
    uint16_t position = 0;
    const dxl::Result r = master.read_word(id, reg::present_position, position);
    if (r != dxl::Result::kOk) {
      silent.push_back(id);
      why = r;
      continue;
    }
    if (master.last_error() != 0)
      std::fprintf(stderr, "motion_edit: id %u reports error 0x%02X; its position is kept\n", id, master.last_error());
    present[id - 1] = position;
  }
  if (!silent.empty()) {
    std::fprintf(stderr, "motion_edit: %s; %s unchanged\n", failed_text(silent, tool::result_text(why)).c_str(),
                 c.file.c_str());
    return kExitDevice;
  }
  csbp::Keyframe frame;
  csbp::keyframe_record(frame, static_cast<uint16_t>(c.frame_ms), present);
  motion::append(file, frame);
  if (!motion::save(c.file, file, error)) return fail(error);
  std::printf("%s: frame %zu: %s\n", c.file.c_str(), file.frames.size(), motion::line_of(frame).c_str());
  return kExitOk;
}

// SYNC_WRITE of the goals of the used slots.
void send_goals(host::PortMaster& master, const std::vector<uint8_t>& slots, const uint16_t* goals) {
  uint8_t ids[csbp::kMotionJoints], data[2 * csbp::kMotionJoints];
  for (std::size_t i = 0; i < slots.size(); ++i) {
    ids[i] = static_cast<uint8_t>(slots[i] + 1);
    data[2 * i] = static_cast<uint8_t>(goals[slots[i]] & 0xFF);
    data[2 * i + 1] = static_cast<uint8_t>(goals[slots[i]] >> 8);
  }
  master.sync_write(reg::goal_position, 2, ids, data, static_cast<uint8_t>(slots.size()));
}

int cmd_play(const Command& c) {
  motion::File file;
  std::string error;
  if (!motion::load(c.file, file, error)) return fail(error);
  if (file.frames.empty()) return fail(c.file + ": no frames to play");
  const std::vector<uint8_t> slots = motion::used_slots(file);
  if (slots.empty()) return fail(c.file + ": every frame keeps every joint");
  host::SerialPort port;
  host::PortMaster master(port);
  if (!open(c, port, master)) return kExitUsage;

  // Every servo of the motion must answer before anything moves; the play
  // starts from where they are, so that turning the torque on jumps nowhere.
  uint16_t goals[csbp::kMotionJoints];
  for (uint16_t& g : goals) g = csbp::kKeepJoint;
  std::vector<uint8_t> silent;
  dxl::Result why = dxl::Result::kOk;
  for (uint8_t slot : slots) {
    const dxl::Result r = master.read_word(static_cast<uint8_t>(slot + 1), reg::present_position, goals[slot]);
    if (r != dxl::Result::kOk) {
      silent.push_back(static_cast<uint8_t>(slot + 1));
      why = r;
    }
  }
  if (!silent.empty()) {
    std::fprintf(stderr, "motion_edit: %s; nothing played\n", failed_text(silent, tool::result_text(why)).c_str());
    return kExitDevice;
  }
  send_goals(master, slots, goals);
  for (uint8_t slot : slots) {
    const dxl::Result r = master.write_byte(static_cast<uint8_t>(slot + 1), reg::torque_enable, 1);
    if (r != dxl::Result::kOk) {
      std::fprintf(stderr, "motion_edit: id %u: %s (torque on)\n", slot + 1, tool::result_text(r));
      return kExitDevice;
    }
  }

  // The CM5's player (cm5_os/csbp/keyframe.cpp) on the wall clock.
  std::vector<csbp::Keyframe> frames;
  for (const motion::Frame& f : file.frames) frames.push_back(f.keyframe);
  const csbp::Clip clip{frames.data(), static_cast<uint8_t>(frames.size())};
  csbp::Player player;
  csbp::player_start(player, goals);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  Clock::time_point next = start;
  uint64_t played_ms = 0;
  for (bool running = true; running;) {
    const double elapsed_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count() * c.speed;
    uint64_t dt = static_cast<uint64_t>(elapsed_ms) - played_ms;
    if (dt > 60000) dt = 60000;
    played_ms += dt;
    running = csbp::player_step(player, clip, static_cast<uint16_t>(dt), goals);
    send_goals(master, slots, goals);
    next += std::chrono::milliseconds(c.period_ms);
    std::this_thread::sleep_until(next);
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();

  // Where the servos got to: up to a second for the last frame to be reached.
  std::vector<uint16_t> present(slots.size(), 0);
  constexpr int kReachedCounts = 10;
  const Clock::time_point settle_end = Clock::now() + std::chrono::seconds(1);
  for (;;) {
    bool reached = true;
    silent.clear();
    for (std::size_t i = 0; i < slots.size(); ++i) {
      const uint8_t id = static_cast<uint8_t>(slots[i] + 1);
      const dxl::Result r = master.read_word(id, reg::present_position, present[i]);
      if (r != dxl::Result::kOk) {
        silent.push_back(id);
        why = r;
      }
      reached = reached && std::abs(present[i] - goals[slots[i]]) <= kReachedCounts;
    }
    if (!silent.empty() || reached || Clock::now() > settle_end) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("%s: %zu frames played in %.2f s\n", c.file.c_str(), frames.size(), seconds);
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const bool answered = std::find(silent.begin(), silent.end(), slots[i] + 1) == silent.end();
    if (!answered) continue;
    const bool reached = std::abs(present[i] - goals[slots[i]]) <= kReachedCounts;
    std::printf("id %u goal %u present %u%s\n", slots[i] + 1, goals[slots[i]], present[i], reached ? "" : " (not reached)");
  }
  if (!silent.empty()) {
    std::fprintf(stderr, "motion_edit: %s after the play\n", failed_text(silent, tool::result_text(why)).c_str());
    return kExitDevice;
  }
  return kExitOk;
}

int cmd_show(const Command& c) {
  motion::File file;
  std::string error;
  if (!motion::load(c.file, file, error)) return fail(error);
  const std::vector<uint8_t> slots = motion::used_slots(file);
  uint32_t total = 0;
  for (const motion::Frame& f : file.frames) total += f.keyframe.duration_ms;
  std::printf("%s: %zu frames, %.3f s\nframe  line     ms     at", c.file.c_str(), file.frames.size(), total / 1000.0);
  for (uint8_t slot : slots) std::printf(" %4u", slot + 1);
  std::printf("\n");
  uint32_t at = 0;
  for (std::size_t i = 0; i < file.frames.size(); ++i) {
    const csbp::Keyframe& k = file.frames[i].keyframe;
    at += k.duration_ms;
    std::printf("%5zu %5zu %6u %6u", i + 1, file.frames[i].line, k.duration_ms, at);
    for (uint8_t slot : slots) {
      if (k.goal[slot] == csbp::kKeepJoint) std::printf("    -");
      else std::printf(" %4u", k.goal[slot]);
    }
    std::printf("\n");
  }
  return kExitOk;
}

int cmd_delete(const Command& c) {
  motion::File file;
  std::string error;
  if (!motion::load(c.file, file, error)) return fail(error);
  if (static_cast<std::size_t>(c.frame_number) > file.frames.size())
    return fail(c.file + " has " + std::to_string(file.frames.size()) + " frames, no frame " +
                 std::to_string(c.frame_number));
  motion::erase(file, static_cast<std::size_t>(c.frame_number - 1));
  if (!motion::save(c.file, file, error)) return fail(error);
  std::printf("%s: frame %ld deleted, %zu left\n", c.file.c_str(), c.frame_number, file.frames.size());
  return kExitOk;
}

int cmd_export(const Command& c) {
  motion::File file;
  std::string error;
  if (!motion::load(c.file, file, error)) return fail(error);
  if (file.frames.empty()) return fail(c.file + ": no frames to export");
  const std::string text = motion::c_array(file, c.c_array, c.file);
  if (c.out.empty()) {
    std::fputs(text.c_str(), stdout);
    return kExitOk;
  }
  std::ofstream out(c.out, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) return fail(c.out + ": cannot write it");
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "-h" || std::string(argv[i]) == "--help") {
      usage("");
      return kExitOk;
    }
  Command c;
  const std::string why = parse_command_line(argc, argv, c);
  if (!why.empty()) return usage(why);
  if (c.verb == "limp") return cmd_limp(c);
  if (c.verb == "capture") return cmd_capture(c);
  if (c.verb == "play") return cmd_play(c);
  if (c.verb == "show") return cmd_show(c);
  if (c.verb == "delete") return cmd_delete(c);
  return cmd_export(c);
}
