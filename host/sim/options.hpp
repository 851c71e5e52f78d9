// robot_sim's command line. Each part of the system adds its options here;
// names of options and of summary fields stay stable from issue to issue.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include "host/models/dc_motor.hpp"

namespace host {

enum class Backend { kHost, kSimavr };
using models::ServoKind;

struct DeviceSpec {
  enum class Type { kServo } type = Type::kServo;
  uint8_t id = 1;
  ServoKind kind = ServoKind::kAx12;
};

struct PushSpec {
  double time_s = 0;
  double impulse[3] = {0, 0, 0};  // N s
  bool robot_frame = false;  // T:FX,FY,FZ:robot: x forward, y left of the trunk's heading at T
  double duration_s = 0;     // T:FX,FY,FZ[:robot]:D: spread over D s (0: in one physics step)
};

struct Options {
  std::string world = "bench";     // bench | field
  std::string robot;               // --robot fumanoid2009|bioloid2007 (field; default fumanoid2009)
  std::string script = "scripted"; // --script stand|limp|scripted (field)
  std::vector<PushSpec> pushes;    // --push T:FX,FY,FZ[:robot][:D]
  std::string controller = "script";  // --controller script|walk|attacker (field)
  // --match keeper|2v2: several robots on the field (match_run.hpp), each
  // cm5_os's planner (--controller attacker's brain); --start moves the
  // attacker (robot 1).
  std::string match;
  bool match_blind = false;  // --match-blind: the robots' cameras do not see each other
  double vx = 0, vy = 0, vyaw = 0;    // --vx, --vy (m/s), --vyaw (rad/s): the walk's command
  std::string walk_off;               // --walk-off sync,ankle,step,stance,frontal|all
  std::string walk_set;               // --walk-set NAME=V,...: the engine's parameters
  // --start X,Y,YAW: m, m, deg. Default the centre spot facing the yellow
  // goal; with --controller walk facing the corner (45 deg), a line that
  // crosses no ball, goal or pole however far the robot walks.
  double start[3] = {0, 0, 0};
  bool start_given = false;
  std::string lying;  // --lying back|front|left|right: start lying there (the stand-ups)
  // --ball X,Y: m. Default (0.5, 0); with --controller attacker both the
  // start and the ball come from --seed (host/sim/play_start.hpp).
  double ball[2] = {0.5, 0.0};
  bool ball_given = false;
  Backend backend = Backend::kHost;
  std::vector<DeviceSpec> devices;
  double duration_s = 10.0;
  // --camera-exposure MS: the camera's exposure, its motion blur
  // (host/world/camera_blur.hpp); 0 none. The attacker's and a match's.
  double camera_exposure_ms = 0.0;
  bool camera_exposure_given = false;
  uint64_t seed = 1;
  bool pty = false;
  uint8_t baud_register = 1;       // 1 Mbps
  std::string summary_path;        // --summary FILE.json
  std::string log_path;            // --log FILE.csv
  std::string plot_dir;            // --plot DIR
  std::string monitor_path;        // --monitor FILE: every packet on the bus, decoded
  std::string scene_path;          // --scene FILE: every body's pose, for tools/robot_view
  std::string avr_dir = "build/avr";  // where --backend simavr finds the images
};

// Parses argv; on a bad command line returns false with `error` set (the
// caller prints it and the usage, and exits 2). --help sets `help`.
bool parse_options(int argc, const char* const* argv, Options& options, bool& help, std::string& error);
const char* usage();

}  // namespace host
