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
};

struct Options {
  std::string world = "bench";     // bench | field
  std::string robot;               // --robot fumanoid2009|bioloid2007 (field; default fumanoid2009)
  std::string script = "scripted"; // --script stand|limp|scripted (field)
  std::vector<PushSpec> pushes;    // --push T:FX,FY,FZ
  Backend backend = Backend::kHost;
  std::vector<DeviceSpec> devices;
  double duration_s = 10.0;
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
